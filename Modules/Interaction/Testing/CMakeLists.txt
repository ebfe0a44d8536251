# Tests beside the code: C++ (event replay and a regression image) and Python.
add_subdirectory(Cxx)
add_subdirectory(Python)
