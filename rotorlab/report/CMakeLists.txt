# Edge module: figures (gnuplot) and the HTML report from an experiment's output files (issue 6).
# It reads what io/ wrote and runs gnuplot as a child process; nothing here simulates.
rotorlab_add_module(report
  SOURCES results.cc figure_rules.cc figures.cc findings_html.cc gnuplot.cc html.cc tables.cc viewer.cc
          viewer_page.cc report.cc
  DEPS core sim metrics experiment io config
  PUBLIC_LIBS nlohmann_json::nlohmann_json fmt::fmt)
# The 3-D viewer (viewer.h) inlines three.js r111 and its OrbitControls from Debian's libjs-three
# (scripts/setup) into every page it writes; read at run time from this folder.
find_path(ROTORLAB_THREE_JS_DIR three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
if(NOT ROTORLAB_THREE_JS_DIR)
  message(WARNING "libjs-three not found: `rotorlab view` will say so (scripts/setup installs it)")
  set(ROTORLAB_THREE_JS_DIR /usr/share/javascript/three)
endif()
set_source_files_properties(viewer.cc PROPERTIES
                            COMPILE_DEFINITIONS "ROTORLAB_THREE_JS_DIR=\"${ROTORLAB_THREE_JS_DIR}\"")
