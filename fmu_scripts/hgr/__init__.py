"""Helpers shared by the FMU scripts and tests/python:

fmu        repository and FMU paths, building the FMUs, unpacking, instances with a log
variables  FMU variable names (gear-1 outputs, mesh, stresses, calculated parameters)
spectrum   amplitudes of spectral lines at known frequencies, and a plotting spectrum
harmonic_plots  plots and summary rows of the harmonic-response CSV (bin harmonic_response)
"""
