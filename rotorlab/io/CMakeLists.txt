# Edge module: atomic file writes, the log CSV writer, JSON helpers, the experiment result files
# and the figure traces.
rotorlab_add_module(io
  SOURCES file_writer.cc csv_writer.cc experiment_writer.cc findings_writer.cc markdown_text.cc
          output_folder.cc run_output.cc run_record_reader.cc trace_writer.cc tuning_writer.cc
  DEPS core experiment config
  PUBLIC_LIBS nlohmann_json::nlohmann_json fmt::fmt)
