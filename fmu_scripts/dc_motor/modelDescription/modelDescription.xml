<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="DcMotorPI" guid="{d1b3eed7-e3ba-ec79-3677-988ab6cacf8f}" description="Separately excited DC motor (armature circuit and rotor inertia) with a PI speed controller on the armature voltage, limited to +-U_max with anti-windup; RK4 with a substep of at most solver.dt" author="helical-gear-rotor project" version="0.1.0" generationTool="helical-gear-rotor (hand-written modelDescription)" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="DcMotorPI" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="rpm"><BaseUnit rad="1" s="-1" factor="0.104719755119660"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="A"><BaseUnit A="1"/></Unit>
    <Unit name="V"><BaseUnit kg="1" m="2" s="-3" A="-1"/></Unit>
    <Unit name="Ohm"><BaseUnit kg="1" m="2" s="-3" A="-2"/></Unit>
    <Unit name="H"><BaseUnit kg="1" m="2" s="-2" A="-2"/></Unit>
    <Unit name="N.m/A"><BaseUnit kg="1" m="2" s="-2" A="-1"/></Unit>
    <Unit name="V.s/rad"><BaseUnit kg="1" m="2" s="-2" A="-1" rad="-1"/></Unit>
    <Unit name="V/rad"><BaseUnit kg="1" m="2" s="-3" A="-1" rad="-1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Model events: model built, initialized, FMU state restored"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning (on by default)"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard: failed steps (on by default)"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (on by default)"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal (on by default)"/>
    <Category name="logCalls" description="Every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="1e-4"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="speed_setpoint" valueReference="1" description="Speed set-point of the PI controller (ramp it for a run-up)" causality="input" variability="continuous"><Real unit="rpm" start="0"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="load_torque" valueReference="2" description="Load torque on the motor shaft, reflected to it (the process load; positive brakes; motor.speed_input = 0 only)" causality="input" variability="continuous"><Real unit="N.m" start="0"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="torque" valueReference="101" description="Torque on the shaft (the rotor FMU's input_torque): the electromagnetic torque k_t i with the motor's own inertia (motor.speed_input = 0), the shaft torque k_t i - b omega when the shaft speed is given (motor.speed_input = 1)" causality="output" variability="continuous" initial="calculated"><Real unit="N.m"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="speed" valueReference="102" description="Motor speed: integrated with motor.J (motor.speed_input = 0; the rotor FMU's input_speed in its dynamometer mode), or the given shaft_speed (motor.speed_input = 1)" causality="output" variability="continuous" initial="calculated"><Real unit="rpm"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="current" valueReference="103" description="Armature current" causality="output" variability="continuous" initial="calculated"><Real unit="A"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="voltage" valueReference="104" description="Armature voltage: the PI controller's output after the limit +-U_max, at the current speed and set-point" causality="output" variability="continuous" initial="calculated"><Real unit="V"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="motor.R" valueReference="201" description="Armature resistance" causality="parameter" variability="fixed"><Real unit="Ohm" min="0" start="0.05"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="motor.L" valueReference="202" description="Armature inductance (L/R = 20 ms)" causality="parameter" variability="fixed"><Real unit="H" min="0" start="1e-3"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="motor.k_t" valueReference="203" description="Torque constant" causality="parameter" variability="fixed"><Real unit="N.m/A" min="0" start="0.5"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="motor.k_e" valueReference="204" description="Back-EMF constant (524 V at 10,000 rpm)" causality="parameter" variability="fixed"><Real unit="V.s/rad" min="0" start="0.5"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="motor.J" valueReference="205" description="Inertia on the motor's speed equation with motor.speed_input = 0: the motor rotor plus whatever train and load it stands for. With motor.speed_input = 1 it does not enter: give the motor's own rotor inertia to the rotor FMU's drive.inertia" causality="parameter" variability="fixed"><Real unit="kg.m2" min="0" start="0.05"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="motor.b" valueReference="206" description="Viscous friction" causality="parameter" variability="fixed"><Real unit="N.m.s/rad" min="0" start="1e-3"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="controller.kp" valueReference="207" description="Proportional gain of the PI speed controller" causality="parameter" variability="fixed"><Real unit="V.s/rad" min="0" start="0.5"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="controller.ki" valueReference="208" description="Integral gain of the PI speed controller" causality="parameter" variability="fixed"><Real unit="V/rad" min="0" start="20"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="controller.u_max" valueReference="209" description="Voltage limit +-U_max (anti-windup: the integrator stops while the output is limited)" causality="parameter" variability="fixed"><Real unit="V" min="0" start="600"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="speed_start" valueReference="210" description="Initial motor speed (the controller integrator starts at the voltage that holds it without load)" causality="parameter" variability="fixed"><Real unit="rpm" start="0"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="solver.dt" valueReference="211" description="Largest RK4 substep" causality="parameter" variability="fixed"><Real unit="s" min="0" start="1e-5"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="shaft_speed" valueReference="3" description="Speed of the driven shaft when motor.speed_input = 1 (the rotor FMU's drive.speed in its torque-driven mode, whose mechanical equation carries the motor's inertia); ignored with 0" causality="input" variability="continuous"><Real unit="rpm" start="0"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="motor.speed_input" valueReference="301" description="0: the motor integrates its speed with motor.J under load_torque; 1: the speed is the input shaft_speed and the torque output is the shaft torque (two-way coupling to a train that carries the motor's inertia)" causality="parameter" variability="fixed"><Integer start="0"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="time" valueReference="0" description="Simulation time, the independent variable (the communication point the FMU is at)" causality="independent" variability="continuous"><Real unit="s"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
