# Aero FMU: core/ is the CFD library (no FMI types); fmu/ (FMI glue) comes with the coupling issue.
add_subdirectory(core)
