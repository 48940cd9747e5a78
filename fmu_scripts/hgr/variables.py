"""Names of the rotor FMU's variables (modelDescription/modelDescription.xml) and the paper's
operating point (Huang et al., Symmetry 18 (2026) 624: the FMU's defaults)."""

SPEED_RPM = 10_000.0  # input_speed [rpm]
TORQUE = 126.0        # input_torque [N·m]
Z1, Z2 = 17, 60       # gear1.teeth, gear2.teeth

GEAR1 = ["gear1.y", "gear1.z", "gear1.theta_x"]  # [m], [m], [rad]
MESH = ["mesh.stiffness", "mesh.force", "mesh.dte"]  # [N/m], [N], [m]
STRESS = ["stress.von_mises_max", "stress.twin_shear_max", "stress.unified_max",
          "stress.tresca_max"]  # equivalent-stress maxima over both shafts [Pa]
SAFETY = "stress.safety_factor"  # yield strength / stress.unified_max
FATIGUE = "stress.fatigue_safety"  # modified Goodman, von Mises equivalents, critical station
CONTACT = ["gear.contact_stress", "gear.contact_safety"]  # ISO 6336-2 sigma_H [Pa], S_H [-]
ROOT_STRESS = ["gear1.root_stress", "gear2.root_stress"]  # ISO 6336-3 sigma_F1, sigma_F2 [Pa]
BENDING = ["gear1.bending_safety", "gear2.bending_safety"]  # S_F1, S_F2 [-]
DYNAMIC = "gear.dynamic_factor"  # tooth-force peak of the step / static tooth force [-]
MODAL = [f"modal.f{i}" for i in range(1, 11)]  # coupled natural frequencies [Hz], ascending
CALCULATED = ["mesh.frequency", "mesh.contact_ratio", "mesh.overlap_ratio",
              "mesh.stiffness_mean"] + MODAL  # calculated parameters, known after initialization
