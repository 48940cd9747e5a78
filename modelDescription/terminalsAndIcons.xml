<?xml version="1.0" encoding="UTF-8"?>
<!-- FMI 3.0 terminals of HelicalGearRotor (FMI 3.0.2, section 2.4 "Terminals and Icons",
  "Definition of Terminals"; packaged as terminalsAndIcons/terminalsAndIcons.xml of the 3.0
  FMU). Every variableName is a variable of modelDescription/modelDescription.xml
  (tests/repository/model_description3.rs).

  terminalKind: the standard asks for reverse-DNS names or, for vendor kinds, a leading
  "_vendorName". The Modelica kind Modelica.Mechanics.Rotational.Interfaces.Flange_a is not
  used: its members are the absolute angle phi [rad] (potential) and the cut torque tau
  [N.m] (flow), while these co-simulation flanges exchange a speed in rpm and a torque, and
  an importer that knows the Modelica kind would look for an angle that is not there. So
  the kind is this project's own, "_helical-gear-rotor_RotationalFlange": members "torque"
  [N.m] and "speed" [rpm, in the sense of rotation]; the DC motor FMU's shaft terminal
  (fmu_scripts/dc_motor/modelDescription/terminalsAndIcons.xml) has the same kind.

  matchingRule "plug": matching by memberName, connected only when both members are
  present (a flange needs both the torque and the speed).

  variableKind: the speed is "signal" (equal in connected terminals: the potential); the
  torque is a flow (connected torques sum to zero), "inflow" when a positive value acts on
  this FMU in the sense of rotation (input_torque drives the rotor), "outflow" when a
  positive value leaves it (load_torque brakes the rotor, i.e. is the torque the rotor
  delivers to the load). The motor's torque output is "outflow": output outflow to input
  inflow fulfils the flow balance without a sign change. -->
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="drive" matchingRule="plug" terminalKind="_helical-gear-rotor_RotationalFlange" description="Drive flange at node 1 (driver shaft input end): drive torque in, speed out (drive.mode 1, torque-driven)">
      <TerminalMemberVariable variableName="input_torque" memberName="torque" variableKind="inflow"/>
      <TerminalMemberVariable variableName="drive.speed" memberName="speed" variableKind="signal"/>
    </Terminal>
    <Terminal name="load" matchingRule="plug" terminalKind="_helical-gear-rotor_RotationalFlange" description="Load flange at the last node of shaft 2: resisting torque in, speed out (drive.mode 1 and 2)">
      <TerminalMemberVariable variableName="load_torque" memberName="torque" variableKind="outflow"/>
      <TerminalMemberVariable variableName="load.speed" memberName="speed" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
