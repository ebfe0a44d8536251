# PVG::GUISupportQt6: the adapter tested in a real Qt6 window (needs an X server: xvfb-run).
add_subdirectory(Cxx)
