# Executables: they only wire libraries to the command line and to DDS.
add_subdirectory(nodes)
add_subdirectory(tecs)
