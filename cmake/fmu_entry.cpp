// Translation unit of an FMU's shared object; all code comes from the <name>_model archive,
// linked whole so that every fmi2 function is present.
