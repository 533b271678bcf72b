# SPDX-License-Identifier: MIT
# The GUI: its widget model, camera and session file without a window, and smoke tests of the
# real window under xvfb-run (skipped with a message when xvfb-run is missing).
meshdiff_add_test(gui_tests
  SOURCES widget_model_test.cpp view_camera_test.cpp session_test.cpp smoke_test.cpp
    numbers_model_test.cpp view_proxy_test.cpp
  LIBS meshdiff_gui_lib)
target_compile_definitions(gui_tests PRIVATE MESHDIFF_TEST_GUI="$<TARGET_FILE:meshdiff-gui>")
add_dependencies(gui_tests meshdiff-gui)
