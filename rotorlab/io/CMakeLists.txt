# Edge module: atomic file writes, the log CSV writer and JSON helpers.
rotorlab_add_module(io
  SOURCES file_writer.cc csv_writer.cc
  DEPS core
  PUBLIC_LIBS nlohmann_json::nlohmann_json fmt::fmt)
