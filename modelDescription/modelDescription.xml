<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HelicalGearRotor" guid="{ec854860-49a3-a5b9-64a4-c38434776bc5}" description="Helical-gear rotor-bearing system: two 6-DOF Timoshenko shafts, helical mesh with time-varying stiffness, anisotropic bearings, eccentric masses, Newmark integration" author="helical-gear-rotor project" version="0.1.0" generationTool="helical-gear-rotor (hand-written modelDescription)" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="HelicalGearRotor" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="deg"><BaseUnit rad="1" factor="0.0174532925199433"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="rpm"><BaseUnit rad="1" s="-1" factor="0.104719755119660"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Model events: model built, initialized, FMU state restored"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning (on by default)"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard: failed steps (on by default)"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (on by default)"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal (on by default)"/>
    <Category name="logCalls" description="Every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.05" stepSize="1e-4"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="input_torque" valueReference="1" description="Drive torque applied at node 1 (driver shaft input end) in drive.mode 0 and 1 (ignored in mode 2, where the speed source drives); a 32 Hz ripple on it is the paper's torsional excitation. Its start value is also the nominal torque of the ISO 6336 low-load correction of the mesh stiffness" causality="input" variability="continuous"><Real unit="N.m" start="126"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="input_speed" valueReference="2" description="Driver speed Omega: prescribed in drive.mode 0 and 2 (its derivative, fmi2SetRealInputDerivatives, is the frame acceleration whose inertial torque loads the train), the initial speed in mode 1 (later values are ignored). The gyroscopic terms, unbalance, mesh phase and mesh frequency follow the speed; the start value sets the automatic solver.dt level 0 and damping.f_j" causality="input" variability="continuous"><Real unit="rpm" start="10000"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="gear1.x" valueReference="101" description="Driver gear (middle node of shaft 1, node 5 in the paper's case) axial displacement" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="gear1.y" valueReference="102" description="Driver gear (middle node of shaft 1, node 5 in the paper's case) lateral displacement in y" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="gear1.z" valueReference="103" description="Driver gear (middle node of shaft 1, node 5 in the paper's case) lateral displacement in z" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="gear1.theta_x" valueReference="104" description="Driver gear (middle node of shaft 1, node 5 in the paper's case) torsional vibratory angle (relative to the nominal rotation)" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="gear1.theta_y" valueReference="105" description="Driver gear (middle node of shaft 1, node 5 in the paper's case) bending rotation about y" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="gear1.theta_z" valueReference="106" description="Driver gear (middle node of shaft 1, node 5 in the paper's case) bending rotation about z" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="gear2.x" valueReference="107" description="Driven gear (middle node of shaft 2, node 14 in the paper's case) axial displacement" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="gear2.y" valueReference="108" description="Driven gear (middle node of shaft 2, node 14 in the paper's case) lateral displacement in y" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="gear2.z" valueReference="109" description="Driven gear (middle node of shaft 2, node 14 in the paper's case) lateral displacement in z" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="gear2.theta_x" valueReference="110" description="Driven gear (middle node of shaft 2, node 14 in the paper's case) torsional vibratory angle (relative to the nominal rotation)" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="gear2.theta_y" valueReference="111" description="Driven gear (middle node of shaft 2, node 14 in the paper's case) bending rotation about y" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="gear2.theta_z" valueReference="112" description="Driven gear (middle node of shaft 2, node 14 in the paper's case) bending rotation about z" causality="output" variability="continuous" initial="calculated"><Real unit="rad"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="bearing1.Fy" valueReference="113" description="Force carried by bearing 1 (first node of shaft 1, node 1 in the paper's case), y component kyy*y + kyz*z + cyy*dy/dt (the reaction on the shaft is its negative; 0 if a model.config has no bearing 1)" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="bearing1.Fz" valueReference="114" description="Force carried by bearing 1 (first node of shaft 1, node 1 in the paper's case), z component kzy*y + kzz*z + czz*dz/dt (the reaction on the shaft is its negative; 0 if a model.config has no bearing 1)" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="bearing2.Fy" valueReference="115" description="Force carried by bearing 2 (last node of shaft 1, node 9 in the paper's case), y component kyy*y + kyz*z + cyy*dy/dt (the reaction on the shaft is its negative; 0 if a model.config has no bearing 2)" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="bearing2.Fz" valueReference="116" description="Force carried by bearing 2 (last node of shaft 1, node 9 in the paper's case), z component kzy*y + kzz*z + czz*dz/dt (the reaction on the shaft is its negative; 0 if a model.config has no bearing 2)" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="bearing3.Fy" valueReference="117" description="Force carried by bearing 3 (first node of shaft 2, node 10 in the paper's case), y component kyy*y + kyz*z + cyy*dy/dt (the reaction on the shaft is its negative; 0 if a model.config has no bearing 3)" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="bearing3.Fz" valueReference="118" description="Force carried by bearing 3 (first node of shaft 2, node 10 in the paper's case), z component kzy*y + kzz*z + czz*dz/dt (the reaction on the shaft is its negative; 0 if a model.config has no bearing 3)" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="bearing4.Fy" valueReference="119" description="Force carried by bearing 4 (last node of shaft 2, node 18 in the paper's case), y component kyy*y + kyz*z + cyy*dy/dt (the reaction on the shaft is its negative; 0 if a model.config has no bearing 4)" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="bearing4.Fz" valueReference="120" description="Force carried by bearing 4 (last node of shaft 2, node 18 in the paper's case), z component kzy*y + kzz*z + czz*dz/dt (the reaction on the shaft is its negative; 0 if a model.config has no bearing 4)" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="mesh.stiffness" valueReference="121" description="Current mesh stiffness k(t) in the transverse plane" causality="output" variability="continuous" initial="calculated"><Real unit="N/m"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="mesh.force" valueReference="122" description="Dynamic normal tooth force k_n delta_n + c_n d(delta_n)/dt along the line of action" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="mesh.dte" valueReference="123" description="Dynamic transmission error along the transverse line of action" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="stress.von_mises_max" valueReference="124" description="Maximum von Mises equivalent stress over both shafts: every element at ξ = 0, 1/2, 1, the continuous maximum around the outer (and inner) surface" causality="output" variability="continuous" initial="calculated"><Real unit="Pa"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="stress.twin_shear_max" valueReference="125" description="Maximum twin-shear equivalent stress over both shafts: every element at ξ = 0, 1/2, 1, the continuous maximum around the outer (and inner) surface" causality="output" variability="continuous" initial="calculated"><Real unit="Pa"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="stress.unified_max" valueReference="126" description="Maximum unified-strength-theory (Yu) equivalent stress over both shafts: every element at ξ = 0, 1/2, 1, the continuous maximum around the outer (and inner) surface" causality="output" variability="continuous" initial="calculated"><Real unit="Pa"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="stress.tresca_max" valueReference="127" description="Maximum Tresca equivalent stress over both shafts: every element at ξ = 0, 1/2, 1, the continuous maximum around the outer (and inner) surface" causality="output" variability="continuous" initial="calculated"><Real unit="Pa"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="stress.safety_factor" valueReference="128" description="Safety factor = material.yield_strength / stress.unified_max (1.7976931348623157e308, the largest double, when stress.unified_max = 0)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="output_torque" valueReference="129" description="Torque the shaft delivers to the driven machine at the last node of shaft 2 (node 18), positive when it drives the load: the load coupling's in drive.mode 0, load_torque plus load.inertia times the node's angular acceleration in modes 1 and 2" causality="output" variability="continuous" initial="calculated"><Real unit="N.m"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="mesh.frequency" valueReference="201" description="Mesh frequency z1*|input_speed|/60 at the start value of input_speed" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="mesh.contact_ratio" valueReference="202" description="Transverse contact ratio epsilon_alpha" causality="calculatedParameter" variability="fixed" initial="calculated"><Real/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="mesh.overlap_ratio" valueReference="203" description="Overlap ratio epsilon_beta" causality="calculatedParameter" variability="fixed" initial="calculated"><Real/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="mesh.stiffness_mean" valueReference="204" description="Mean mesh stiffness over one mesh period (ISO 6336-1 method B, transverse plane)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="N/m"/></ScalarVariable>
    <!-- 36 --><ScalarVariable name="modal.f1" valueReference="205" description="Undamped natural frequency 1 of the coupled system (mean mesh stiffness, gyroscopic terms, the constant part of the dynamic eccentric masses: 28.92 Hz where the bare rotor has 29.16 Hz in the paper's case) at the start speed, ascending (rigid-body modes excluded; 0 if the model has fewer modes)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 37 --><ScalarVariable name="modal.f2" valueReference="206" description="Undamped natural frequency 2 of the coupled system (mean mesh stiffness, gyroscopic terms, the constant part of the dynamic eccentric masses: 28.92 Hz where the bare rotor has 29.16 Hz in the paper's case) at the start speed, ascending (rigid-body modes excluded; 0 if the model has fewer modes)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 38 --><ScalarVariable name="modal.f3" valueReference="207" description="Undamped natural frequency 3 of the coupled system (mean mesh stiffness, gyroscopic terms, the constant part of the dynamic eccentric masses: 28.92 Hz where the bare rotor has 29.16 Hz in the paper's case) at the start speed, ascending (rigid-body modes excluded; 0 if the model has fewer modes)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 39 --><ScalarVariable name="modal.f4" valueReference="208" description="Undamped natural frequency 4 of the coupled system (mean mesh stiffness, gyroscopic terms, the constant part of the dynamic eccentric masses: 28.92 Hz where the bare rotor has 29.16 Hz in the paper's case) at the start speed, ascending (rigid-body modes excluded; 0 if the model has fewer modes)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 40 --><ScalarVariable name="modal.f5" valueReference="209" description="Undamped natural frequency 5 of the coupled system (mean mesh stiffness, gyroscopic terms, the constant part of the dynamic eccentric masses: 28.92 Hz where the bare rotor has 29.16 Hz in the paper's case) at the start speed, ascending (rigid-body modes excluded; 0 if the model has fewer modes)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 41 --><ScalarVariable name="modal.f6" valueReference="210" description="Undamped natural frequency 6 of the coupled system (mean mesh stiffness, gyroscopic terms, the constant part of the dynamic eccentric masses: 28.92 Hz where the bare rotor has 29.16 Hz in the paper's case) at the start speed, ascending (rigid-body modes excluded; 0 if the model has fewer modes)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 42 --><ScalarVariable name="modal.f7" valueReference="211" description="Undamped natural frequency 7 of the coupled system (mean mesh stiffness, gyroscopic terms, the constant part of the dynamic eccentric masses: 28.92 Hz where the bare rotor has 29.16 Hz in the paper's case) at the start speed, ascending (rigid-body modes excluded; 0 if the model has fewer modes)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 43 --><ScalarVariable name="modal.f8" valueReference="212" description="Undamped natural frequency 8 of the coupled system (mean mesh stiffness, gyroscopic terms, the constant part of the dynamic eccentric masses: 28.92 Hz where the bare rotor has 29.16 Hz in the paper's case) at the start speed, ascending (rigid-body modes excluded; 0 if the model has fewer modes)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 44 --><ScalarVariable name="modal.f9" valueReference="213" description="Undamped natural frequency 9 of the coupled system (mean mesh stiffness, gyroscopic terms, the constant part of the dynamic eccentric masses: 28.92 Hz where the bare rotor has 29.16 Hz in the paper's case) at the start speed, ascending (rigid-body modes excluded; 0 if the model has fewer modes)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 45 --><ScalarVariable name="modal.f10" valueReference="214" description="Undamped natural frequency 10 of the coupled system (mean mesh stiffness, gyroscopic terms, the constant part of the dynamic eccentric masses: 28.92 Hz where the bare rotor has 29.16 Hz in the paper's case) at the start speed, ascending (rigid-body modes excluded; 0 if the model has fewer modes)" causality="calculatedParameter" variability="fixed" initial="calculated"><Real unit="Hz"/></ScalarVariable>
    <!-- 46 --><ScalarVariable name="shaft.length" valueReference="301" description="Length of each shaft (> 0)" causality="parameter" variability="fixed"><Real unit="m" start="1.0"/></ScalarVariable>
    <!-- 47 --><ScalarVariable name="shaft.radius" valueReference="302" description="Radius of the solid circular shaft section (> 0)" causality="parameter" variability="fixed"><Real unit="m" start="0.015"/></ScalarVariable>
    <!-- 48 --><ScalarVariable name="material.E" valueReference="303" description="Young's modulus (> 0)" causality="parameter" variability="fixed"><Real unit="Pa" start="2.1e11"/></ScalarVariable>
    <!-- 49 --><ScalarVariable name="material.nu" valueReference="304" description="Poisson's ratio, in (-1, 0.5)" causality="parameter" variability="fixed"><Real start="0.3"/></ScalarVariable>
    <!-- 50 --><ScalarVariable name="material.rho" valueReference="305" description="Density (> 0)" causality="parameter" variability="fixed"><Real unit="kg/m3" start="7850"/></ScalarVariable>
    <!-- 51 --><ScalarVariable name="material.yield_strength" valueReference="306" description="Yield strength (> 0; reference of stress.safety_factor)" causality="parameter" variability="fixed"><Real unit="Pa" start="835e6"/></ScalarVariable>
    <!-- 52 --><ScalarVariable name="bearing.kyy" valueReference="307" description="Bearing stiffness yy (all four bearings)" causality="parameter" variability="fixed"><Real min="0" unit="N/m" start="2e8"/></ScalarVariable>
    <!-- 53 --><ScalarVariable name="bearing.kzz" valueReference="308" description="Bearing stiffness zz (all four bearings)" causality="parameter" variability="fixed"><Real min="0" unit="N/m" start="4e8"/></ScalarVariable>
    <!-- 54 --><ScalarVariable name="bearing.kyz" valueReference="309" description="Bearing cross stiffness yz (all four bearings)" causality="parameter" variability="fixed"><Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 55 --><ScalarVariable name="bearing.kzy" valueReference="310" description="Bearing cross stiffness zy (all four bearings)" causality="parameter" variability="fixed"><Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 56 --><ScalarVariable name="bearing.cyy" valueReference="311" description="Bearing damping yy (all four bearings)" causality="parameter" variability="fixed"><Real min="0" unit="N.s/m" start="0"/></ScalarVariable>
    <!-- 57 --><ScalarVariable name="bearing.czz" valueReference="312" description="Bearing damping zz (all four bearings)" causality="parameter" variability="fixed"><Real min="0" unit="N.s/m" start="0"/></ScalarVariable>
    <!-- 58 --><ScalarVariable name="bearing.kx_stop" valueReference="313" description="Axial stop stiffness at the first node of each shaft (nodes 1 and 10; > 0)" causality="parameter" variability="fixed"><Real unit="N/m" start="1e8"/></ScalarVariable>
    <!-- 59 --><ScalarVariable name="gear1.mass" valueReference="314" description="Driver gear mass (> 0)" causality="parameter" variability="fixed"><Real unit="kg" start="9.2"/></ScalarVariable>
    <!-- 60 --><ScalarVariable name="gear1.Id" valueReference="315" description="Driver gear diametral moment of inertia" causality="parameter" variability="fixed"><Real unit="kg.m2" min="0" start="0.03"/></ScalarVariable>
    <!-- 61 --><ScalarVariable name="gear1.Ip" valueReference="316" description="Driver gear polar moment of inertia" causality="parameter" variability="fixed"><Real unit="kg.m2" min="0" start="0.06"/></ScalarVariable>
    <!-- 62 --><ScalarVariable name="gear2.mass" valueReference="317" description="Driven gear mass (> 0)" causality="parameter" variability="fixed"><Real unit="kg" start="46.2"/></ScalarVariable>
    <!-- 63 --><ScalarVariable name="gear2.Id" valueReference="318" description="Driven gear diametral moment of inertia" causality="parameter" variability="fixed"><Real unit="kg.m2" min="0" start="0.5"/></ScalarVariable>
    <!-- 64 --><ScalarVariable name="gear2.Ip" valueReference="319" description="Driven gear polar moment of inertia" causality="parameter" variability="fixed"><Real unit="kg.m2" min="0" start="0.98"/></ScalarVariable>
    <!-- 65 --><ScalarVariable name="gear.normal_module" valueReference="320" description="Normal module m_n (> 0)" causality="parameter" variability="fixed"><Real unit="m" start="0.003"/></ScalarVariable>
    <!-- 66 --><ScalarVariable name="gear.helix_angle" valueReference="321" description="Helix angle beta, in [0, 45) deg (gear 1 right hand, gear 2 left hand)" causality="parameter" variability="fixed"><Real unit="deg" start="20"/></ScalarVariable>
    <!-- 67 --><ScalarVariable name="gear.normal_pressure_angle" valueReference="322" description="Normal pressure angle alpha_n, in (0, 35) deg" causality="parameter" variability="fixed"><Real unit="deg" start="20"/></ScalarVariable>
    <!-- 68 --><ScalarVariable name="gear.face_width" valueReference="323" description="Face width b (> 0)" causality="parameter" variability="fixed"><Real unit="m" start="0.03"/></ScalarVariable>
    <!-- 69 --><ScalarVariable name="gear.mesh_damping_ratio" valueReference="324" description="Mesh damping ratio zeta_m (c_m = 2 zeta_m sqrt(k m_e))" causality="parameter" variability="fixed"><Real min="0" start="0.05"/></ScalarVariable>
    <!-- 70 --><ScalarVariable name="unbalance1.mass" valueReference="325" description="Unbalance mass on gear 1" causality="parameter" variability="fixed"><Real unit="kg" min="0" start="0.2"/></ScalarVariable>
    <!-- 71 --><ScalarVariable name="unbalance1.eccentricity" valueReference="326" description="Unbalance eccentricity on gear 1" causality="parameter" variability="fixed"><Real unit="m" min="0" start="0.02"/></ScalarVariable>
    <!-- 72 --><ScalarVariable name="unbalance2.mass" valueReference="327" description="Unbalance mass on gear 2" causality="parameter" variability="fixed"><Real unit="kg" min="0" start="0.2"/></ScalarVariable>
    <!-- 73 --><ScalarVariable name="unbalance2.eccentricity" valueReference="328" description="Unbalance eccentricity on gear 2" causality="parameter" variability="fixed"><Real unit="m" min="0" start="0.02"/></ScalarVariable>
    <!-- 74 --><ScalarVariable name="load.torsional_stiffness" valueReference="329" description="Torsional stiffness of the load coupling at the last node of shaft 2 (> 0; drive.mode 0 only)" causality="parameter" variability="fixed"><Real unit="N.m/rad" start="1e5"/></ScalarVariable>
    <!-- 75 --><ScalarVariable name="load.torsional_damping" valueReference="330" description="Torsional damping of the load coupling (drive.mode 0 only)" causality="parameter" variability="fixed"><Real unit="N.m.s/rad" min="0" start="0"/></ScalarVariable>
    <!-- 76 --><ScalarVariable name="damping.ratio" valueReference="331" description="Rayleigh damping ratio lambda" causality="parameter" variability="fixed"><Real min="0" start="0.02"/></ScalarVariable>
    <!-- 77 --><ScalarVariable name="damping.f_i" valueReference="332" description="Lower Rayleigh band frequency (0 = automatic: first natural frequency of the coupled system at rest)" causality="parameter" variability="fixed"><Real unit="Hz" min="0" start="0"/></ScalarVariable>
    <!-- 78 --><ScalarVariable name="damping.f_j" valueReference="333" description="Upper Rayleigh band frequency (0 = automatic: mesh frequency at the start speed, or 20 f_i at standstill)" causality="parameter" variability="fixed"><Real unit="Hz" min="0" start="0"/></ScalarVariable>
    <!-- 79 --><ScalarVariable name="ust.b" valueReference="334" description="Unified strength theory parameter b, in [0, 1] (0.5 approximates von Mises)" causality="parameter" variability="fixed"><Real min="0" max="1" start="0.5"/></ScalarVariable>
    <!-- 80 --><ScalarVariable name="ust.alpha" valueReference="335" description="Unified strength theory tension/compression strength ratio alpha, in (0, 1]" causality="parameter" variability="fixed"><Real start="1.0"/></ScalarVariable>
    <!-- 81 --><ScalarVariable name="solver.dt" valueReference="336" description="Largest internal Newmark step (0 = automatic: levels dt0/2^k keeping at least 20 steps per mesh period at the current speed, dt0 = 1/20 of the mesh period at the start speed, at least 1000 rpm; 1.7647e-5 s for the paper's case). An explicit value with fewer than 10 steps per mesh period at the current speed logs a warning" causality="parameter" variability="fixed"><Real unit="s" min="0" start="0"/></ScalarVariable>
    <!-- 82 --><ScalarVariable name="newmark.gamma" valueReference="337" description="Newmark gamma (>= 0.5, unconditional stability)" causality="parameter" variability="fixed"><Real start="0.5"/></ScalarVariable>
    <!-- 83 --><ScalarVariable name="newmark.beta" valueReference="338" description="Newmark beta (>= (gamma + 0.5)^2 / 4, unconditional stability)" causality="parameter" variability="fixed"><Real start="0.25"/></ScalarVariable>
    <!-- 84 --><ScalarVariable name="shaft.elements" valueReference="401" description="Number of Timoshenko elements per shaft (even, in [2, 128]: each gear sits at the middle node)" causality="parameter" variability="fixed"><Integer start="8"/></ScalarVariable>
    <!-- 85 --><ScalarVariable name="gear1.teeth" valueReference="402" description="Number of teeth z1 of the driver gear (>= 1; the pair must mesh without undercut or tip interference)" causality="parameter" variability="fixed"><Integer start="17"/></ScalarVariable>
    <!-- 86 --><ScalarVariable name="gear2.teeth" valueReference="403" description="Number of teeth z2 of the driven gear (>= 1)" causality="parameter" variability="fixed"><Integer start="60"/></ScalarVariable>
    <!-- 87 --><ScalarVariable name="mesh.model" valueReference="404" description="Mesh stiffness model: 0 constant mean, 1 time-varying, 2 table (only with a model.config file holding gear_pair.mesh_table)" causality="parameter" variability="fixed"><Integer start="1"/></ScalarVariable>
    <!-- 88 --><ScalarVariable name="unbalance.model" valueReference="405" description="Unbalance model: 0 none, 1 constant rotating force, 2 dynamic eccentric element" causality="parameter" variability="fixed"><Integer start="2"/></ScalarVariable>
    <!-- 89 --><ScalarVariable name="unbalance.paper_faithful" valueReference="406" description="1 keeps the paper's spurious torsional unbalance term, 0 omits it" causality="parameter" variability="fixed"><Integer start="0"/></ScalarVariable>
    <!-- 90 --><ScalarVariable name="model.config" valueReference="501" description="Optional JSON rotor specification (RotorSpec) replacing the geometry; a relative path resolves against the FMU's resources directory (e.g. paper_case.json), an absolute path is used as is. It overrides shaft.*, material.*, bearing.*, gear1.*, gear2.*, gear.*, mesh.model, mesh.backlash, unbalance1.*, unbalance2.*, load.* and drive.* (its drive object); empty = the parameters" causality="parameter" variability="fixed"><String start=""/></ScalarVariable>
    <!-- 91 --><ScalarVariable name="solver.reduction" valueReference="407" description="Modal reduction: 0 = the full finite-element model; m in [1, 1000] = the lowest m modes of the constant structure (with the mean mesh) plus static attachment vectors at the gear, drive and load-coupling DOFs, the time-varying mesh and eccentric terms applied exactly in the reduced coordinates (per-step cost independent of shaft.elements; m = 40 is within 1e-3 of the full model on the paper's case)" causality="parameter" variability="fixed"><Integer start="0"/></ScalarVariable>
    <!-- 92 --><ScalarVariable name="load_torque" valueReference="3" description="Resisting torque of the driven machine at the last node of shaft 2, positive against its rotation (drive.mode 1 and 2; ignored in mode 0, where the load coupling holds the speed)" causality="input" variability="continuous"><Real unit="N.m" start="0"/></ScalarVariable>
    <!-- 93 --><ScalarVariable name="drive.speed" valueReference="130" description="Speed of node 1 (the drive), nominal plus vibratory, in the sense of the driver's rotation" causality="output" variability="continuous" initial="calculated"><Real unit="rpm"/></ScalarVariable>
    <!-- 94 --><ScalarVariable name="load.speed" valueReference="131" description="Speed of the last node of shaft 2 (the load), nominal plus vibratory, in the sense of its rotation" causality="output" variability="continuous" initial="calculated"><Real unit="rpm"/></ScalarVariable>
    <!-- 95 --><ScalarVariable name="drive.torque" valueReference="132" description="Torque delivered at node 1: input_torque in drive.mode 0 and 1, the drive coupling's torque (what the speed source delivers) in mode 2" causality="output" variability="continuous" initial="calculated"><Real unit="N.m"/></ScalarVariable>
    <!-- 96 --><ScalarVariable name="drive.mode" valueReference="408" description="Drive mode: 0 dynamometer (input_speed prescribed, the load coupling holds the driven speed), 1 torque-driven (input_torque and load_torque drive a free train whose speed is a state; input_speed is the initial speed), 2 speed-driven (input_speed drives node 1 through the drive coupling; load_torque at the last node of shaft 2)" causality="parameter" variability="fixed"><Integer start="0"/></ScalarVariable>
    <!-- 97 --><ScalarVariable name="drive.torsional_stiffness" valueReference="339" description="Torsional stiffness of the drive coupling from node 1 to the speed source (drive.mode 2; > 0)" causality="parameter" variability="fixed"><Real unit="N.m/rad" start="1e7"/></ScalarVariable>
    <!-- 98 --><ScalarVariable name="drive.torsional_damping" valueReference="340" description="Torsional damping of the drive coupling (drive.mode 2)" causality="parameter" variability="fixed"><Real unit="N.m.s/rad" min="0" start="0"/></ScalarVariable>
    <!-- 99 --><ScalarVariable name="load.inertia" valueReference="341" description="Inertia of the driven machine at the last node of shaft 2 (every drive.mode)" causality="parameter" variability="fixed"><Real unit="kg.m2" min="0" start="0"/></ScalarVariable>
    <!-- 100 --><ScalarVariable name="drive.inertia" valueReference="342" description="Inertia of the driving machine (a motor's rotor) at node 1 (every drive.mode; with a motor FMU in torque-driven coupling, the motor's own rotor inertia)" causality="parameter" variability="fixed"><Real unit="kg.m2" min="0" start="0"/></ScalarVariable>
    <!-- 101 --><ScalarVariable name="stress.fatigue_safety" valueReference="133" description="Fatigue safety factor at the critical station: modified Goodman with von Mises equivalent stresses, 1 / (sigma_a'/material.endurance_limit + sigma_m'/material.tensile_strength), all bending taken as fully reversed, size and surface factors 1 (1.7976931348623157e308, the largest double, for an unloaded rotor)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 102 --><ScalarVariable name="material.endurance_limit" valueReference="343" description="Fatigue (endurance) limit in rotating bending of a polished specimen (> 0, at most material.tensile_strength; default 0.5 x 1080 MPa for 17CrNiMo6: S_e = 0.5 S_ut, Shigley ch. 6 and DIN 743-3)" causality="parameter" variability="fixed"><Real unit="Pa" start="540e6"/></ScalarVariable>
    <!-- 103 --><ScalarVariable name="material.tensile_strength" valueReference="344" description="Ultimate tensile strength (> 0; default 1080 MPa, the minimum of 17CrNiMo6 / 18CrNiMo7-6 blank hardened, EN 10084)" causality="parameter" variability="fixed"><Real unit="Pa" start="1080e6"/></ScalarVariable>
    <!-- 104 --><ScalarVariable name="gear.contact_stress" valueReference="134" description="Tooth contact (pitting) stress sigma_H of ISO 6336-2:2019 method B from the instantaneous dynamic normal tooth force mesh.force (K_v = 1: the dynamic factor is the simulation's), the larger of pinion (Z_B) and wheel (Z_D); 0 without a gear pair" causality="output" variability="continuous" initial="calculated"><Real unit="Pa"/></ScalarVariable>
    <!-- 105 --><ScalarVariable name="gear.contact_safety" valueReference="135" description="Pitting safety factor S_H = gear.contact_limit / gear.contact_stress, life and lubrication factors Z_NT Z_L Z_v Z_R Z_W Z_X = 1 (1.7976931348623157e308, the largest double, when gear.contact_stress = 0)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 106 --><ScalarVariable name="gear.contact_limit" valueReference="345" description="Allowable stress number for contact sigma_Hlim (> 0; default 1500 MPa: case-hardened wrought steel, quality MQ, ISO 6336-5); used with a model.config too" causality="parameter" variability="fixed"><Real unit="Pa" start="1500e6"/></ScalarVariable>
    <!-- 107 --><ScalarVariable name="gear.application_factor" valueReference="346" description="Application factor K_A of ISO 6336-1 (1 to 1000); used with a model.config too" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>
    <!-- 108 --><ScalarVariable name="gear.face_load_factor" valueReference="347" description="Face load factor for the contact stress K_H_beta of ISO 6336-1 (1 to 1000; the root stress uses K_F_beta = K_H_beta^N_F); used with a model.config too" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>
    <!-- 109 --><ScalarVariable name="gear.transverse_load_factor" valueReference="348" description="Transverse load factor for the contact stress K_H_alpha of ISO 6336-1 (1 to 1000; the root stress uses K_F_alpha = K_H_alpha); used with a model.config too" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>
    <!-- 110 --><ScalarVariable name="mesh.force_peak" valueReference="136" description="Largest magnitude of the dynamic normal tooth force mesh.force over the internal steps of the last communication step (after initialization: the initial force)" causality="output" variability="continuous" initial="calculated"><Real unit="N"/></ScalarVariable>
    <!-- 111 --><ScalarVariable name="gear.dynamic_factor" valueReference="137" description="Dynamic factor from the simulation: mesh.force_peak / the static normal tooth force at the current input_torque, |T| / (r_b1 cos beta_b) (0 when input_torque = 0)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 112 --><ScalarVariable name="gear1.root_stress" valueReference="138" description="Tooth-root bending stress sigma_F of the pinion (gear 1) after ISO 6336-3:2019 method B from the instantaneous dynamic normal tooth force mesh.force (K_v = 1: the dynamic factor is the simulation's; load at the outer point of single pair tooth contact, K_F_beta = gear.face_load_factor^N_F, K_F_alpha = gear.transverse_load_factor); 0 without a gear pair" causality="output" variability="continuous" initial="calculated"><Real unit="Pa"/></ScalarVariable>
    <!-- 113 --><ScalarVariable name="gear2.root_stress" valueReference="139" description="Tooth-root bending stress sigma_F of the wheel (gear 2), as gear1.root_stress" causality="output" variability="continuous" initial="calculated"><Real unit="Pa"/></ScalarVariable>
    <!-- 114 --><ScalarVariable name="gear1.bending_safety" valueReference="140" description="Tooth-root bending safety factor of the pinion S_F = gear.bending_limit Y_ST / gear1.root_stress with Y_ST = 2, life, notch-sensitivity, surface and size factors Y_NT Y_delta_relT Y_R_relT Y_X = 1 (1.7976931348623157e308, the largest double, when gear1.root_stress = 0)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 115 --><ScalarVariable name="gear2.bending_safety" valueReference="141" description="Tooth-root bending safety factor of the wheel, as gear1.bending_safety with gear2.root_stress" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 116 --><ScalarVariable name="gear.bending_limit" valueReference="349" description="Nominal stress number for bending sigma_Flim (> 0; default 500 MPa: case-hardened wrought steel, quality MQ, ISO 6336-5); used with a model.config too" causality="parameter" variability="fixed"><Real unit="Pa" start="500e6"/></ScalarVariable>
    <!-- 117 --><ScalarVariable name="mesh.backlash" valueReference="350" description="Normal backlash j_bn of the gear pair along the contact normal (>= 0; default 0: the linear mesh, which never separates): the tooth force is k(t) delta + c delta_dot on the drive flanks (delta > 0), 0 with no mesh damping while apart (-j &lt;= delta &lt;= 0), k(t) (delta + j) + c delta_dot on the back flanks; overridden by a model.config (its gear_pair.backlash)" causality="parameter" variability="fixed"><Real unit="m" start="0"/></ScalarVariable>
    <!-- 118 --><ScalarVariable name="mesh.contact" valueReference="142" description="Signed fraction of the last communication step in tooth contact: time on the drive flanks minus time on the back flanks, over the step (1 = always on the drive flanks, always without backlash; 0 = apart; -1 = always on the back flanks; after initialization: the start state's sign)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 119 --><ScalarVariable name="modal.zeta1" valueReference="215" description="Damping ratio of damped mode 1 of the coupled system at the start speed (mean mesh stiffness and mesh damping, Rayleigh, bearing and stop damping, gyroscopic terms: the modes of modal.f*, in the order of their damped frequencies; log decrement = 2 pi zeta / sqrt(1 - zeta^2)); 0 if the model has fewer modes, or more than 780 DOF without solver.reduction" causality="calculatedParameter" variability="fixed" initial="calculated"><Real/></ScalarVariable>
    <!-- 120 --><ScalarVariable name="modal.zeta2" valueReference="216" description="Damping ratio of damped mode 2 of the coupled system at the start speed (mean mesh stiffness and mesh damping, Rayleigh, bearing and stop damping, gyroscopic terms: the modes of modal.f*, in the order of their damped frequencies; log decrement = 2 pi zeta / sqrt(1 - zeta^2)); 0 if the model has fewer modes, or more than 780 DOF without solver.reduction" causality="calculatedParameter" variability="fixed" initial="calculated"><Real/></ScalarVariable>
    <!-- 121 --><ScalarVariable name="modal.zeta3" valueReference="217" description="Damping ratio of damped mode 3 of the coupled system at the start speed (mean mesh stiffness and mesh damping, Rayleigh, bearing and stop damping, gyroscopic terms: the modes of modal.f*, in the order of their damped frequencies; log decrement = 2 pi zeta / sqrt(1 - zeta^2)); 0 if the model has fewer modes, or more than 780 DOF without solver.reduction" causality="calculatedParameter" variability="fixed" initial="calculated"><Real/></ScalarVariable>
    <!-- 122 --><ScalarVariable name="modal.zeta4" valueReference="218" description="Damping ratio of damped mode 4 of the coupled system at the start speed (mean mesh stiffness and mesh damping, Rayleigh, bearing and stop damping, gyroscopic terms: the modes of modal.f*, in the order of their damped frequencies; log decrement = 2 pi zeta / sqrt(1 - zeta^2)); 0 if the model has fewer modes, or more than 780 DOF without solver.reduction" causality="calculatedParameter" variability="fixed" initial="calculated"><Real/></ScalarVariable>
    <!-- 123 --><ScalarVariable name="modal.zeta5" valueReference="219" description="Damping ratio of damped mode 5 of the coupled system at the start speed (mean mesh stiffness and mesh damping, Rayleigh, bearing and stop damping, gyroscopic terms: the modes of modal.f*, in the order of their damped frequencies; log decrement = 2 pi zeta / sqrt(1 - zeta^2)); 0 if the model has fewer modes, or more than 780 DOF without solver.reduction" causality="calculatedParameter" variability="fixed" initial="calculated"><Real/></ScalarVariable>
    <!-- 124 --><ScalarVariable name="modal.zeta6" valueReference="220" description="Damping ratio of damped mode 6 of the coupled system at the start speed (mean mesh stiffness and mesh damping, Rayleigh, bearing and stop damping, gyroscopic terms: the modes of modal.f*, in the order of their damped frequencies; log decrement = 2 pi zeta / sqrt(1 - zeta^2)); 0 if the model has fewer modes, or more than 780 DOF without solver.reduction" causality="calculatedParameter" variability="fixed" initial="calculated"><Real/></ScalarVariable>
    <!-- 125 --><ScalarVariable name="modal.zeta7" valueReference="221" description="Damping ratio of damped mode 7 of the coupled system at the start speed (mean mesh stiffness and mesh damping, Rayleigh, bearing and stop damping, gyroscopic terms: the modes of modal.f*, in the order of their damped frequencies; log decrement = 2 pi zeta / sqrt(1 - zeta^2)); 0 if the model has fewer modes, or more than 780 DOF without solver.reduction" causality="calculatedParameter" variability="fixed" initial="calculated"><Real/></ScalarVariable>
    <!-- 126 --><ScalarVariable name="modal.zeta8" valueReference="222" description="Damping ratio of damped mode 8 of the coupled system at the start speed (mean mesh stiffness and mesh damping, Rayleigh, bearing and stop damping, gyroscopic terms: the modes of modal.f*, in the order of their damped frequencies; log decrement = 2 pi zeta / sqrt(1 - zeta^2)); 0 if the model has fewer modes, or more than 780 DOF without solver.reduction" causality="calculatedParameter" variability="fixed" initial="calculated"><Real/></ScalarVariable>
    <!-- 127 --><ScalarVariable name="modal.zeta9" valueReference="223" description="Damping ratio of damped mode 9 of the coupled system at the start speed (mean mesh stiffness and mesh damping, Rayleigh, bearing and stop damping, gyroscopic terms: the modes of modal.f*, in the order of their damped frequencies; log decrement = 2 pi zeta / sqrt(1 - zeta^2)); 0 if the model has fewer modes, or more than 780 DOF without solver.reduction" causality="calculatedParameter" variability="fixed" initial="calculated"><Real/></ScalarVariable>
    <!-- 128 --><ScalarVariable name="modal.zeta10" valueReference="224" description="Damping ratio of damped mode 10 of the coupled system at the start speed (mean mesh stiffness and mesh damping, Rayleigh, bearing and stop damping, gyroscopic terms: the modes of modal.f*, in the order of their damped frequencies; log decrement = 2 pi zeta / sqrt(1 - zeta^2)); 0 if the model has fewer modes, or more than 780 DOF without solver.reduction" causality="calculatedParameter" variability="fixed" initial="calculated"><Real/></ScalarVariable>
    <!-- 129 --><ScalarVariable name="time" valueReference="0" description="Simulation time, the independent variable (the communication point the FMU is at)" causality="independent" variability="continuous"><Real unit="s"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="118" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="101"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
