"""The project's FMPy scripts, run as modules from the repository root:

    python -m fmu_scripts.paper_case [--short] [--horizon S] [--out DIR]
    python -m fmu_scripts.sweep STUDY.yaml [--serial | --scheduler ADDRESS]
    python -m fmu_scripts.cosim_motor [--short]
    python -m fmu_scripts.cross_check [--out DIR]

and fmu_scripts.hgr, the helpers they and tests/python share.
"""
