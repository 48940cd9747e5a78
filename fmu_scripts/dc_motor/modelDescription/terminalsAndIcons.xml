<?xml version="1.0" encoding="UTF-8"?>
<!-- FMI 3.0 terminal of DcMotorPI (FMI 3.0.2, section 2.4 "Terminals and Icons";
  packaged as terminalsAndIcons/terminalsAndIcons.xml of the 3.0 FMU): the motor shaft, of
  the kind "_helical-gear-rotor_RotationalFlange" that the rotor FMU's drive flange has (why
  this project's own kind and not Modelica's Flange_a, and the sign conventions:
  modelDescription/terminalsAndIcons.xml of the repository root). Members: "torque" [N.m],
  an outflow (a positive torque leaves the motor and drives the shaft), and "speed" [rpm],
  a signal; matchingRule "plug". The pair is the two-way coupling of motor.speed_input = 1:
  torque -> the rotor's input_torque, the rotor's drive.speed -> shaft_speed. -->
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="shaft" matchingRule="plug" terminalKind="_helical-gear-rotor_RotationalFlange" description="Motor shaft: torque out, shaft speed in (motor.speed_input = 1)">
      <TerminalMemberVariable variableName="torque" memberName="torque" variableKind="outflow"/>
      <TerminalMemberVariable variableName="shaft_speed" memberName="speed" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
