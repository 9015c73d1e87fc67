# Aero discipline: core/ (finite-volume Euler solver and the aero models, no FMI types) and
# fmu/ (the aero FMU, FMI glue only).
add_subdirectory(core)
add_subdirectory(fmu)
