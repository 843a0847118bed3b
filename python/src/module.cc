// The rotorlab Python extension (_rotorlab): the module, its errors, scenarios, plugins and the
// report. controller.cc adds simulate and run_experiment, env.cc the environments.
#include "module.h"

#include <fmt/format.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rotorlab/config/builtin.h"
#include "rotorlab/config/config_error.h"
#include "rotorlab/config/experiment_reader.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/control/controller_registry.h"
#include "rotorlab/core/params.h"
#include "rotorlab/io/file_writer.h"
#include "rotorlab/io/output_folder.h"
#include "rotorlab/plugin/plugin_loader.h"
#include "rotorlab/report/report.h"
#include "rotorlab/report/results.h"
#include "rotorlab/report/viewer.h"
#include "rotorlab/version.h"

namespace rotorlab::python {
namespace {

py::object VectorValue(const double* v, int rows, int cols, bool matrix) {
  // Eigen stores column-major: entry (r, c) is at r + c * rows.
  if (!matrix) {
    py::list out;
    for (int i = 0; i < rows; ++i) out.append(v[i]);
    return out;
  }
  py::list out;
  for (int r = 0; r < rows; ++r) {
    py::list row;
    for (int c = 0; c < cols; ++c) row.append(v[r + c * rows]);
    out.append(std::move(row));
  }
  return out;
}

py::dict SectionToDict(const ParamSchema& schema, const void* object);

py::object FieldToPython(const ParamField& f, const void* object) {
  void* obj = const_cast<void*>(object);  // the access functions take void*; nothing is written
  switch (f.type) {
    case ParamType::kReal:
      return py::float_(f.Ref<double>(obj));
    case ParamType::kOptionalReal: {
      const auto& v = f.Ref<std::optional<double>>(obj);
      return v ? py::object(py::float_(*v)) : py::object(py::none());
    }
    case ParamType::kInteger:
      return py::int_(f.Ref<int>(obj));
    case ParamType::kUnsigned:
      return py::int_(f.Ref<std::uint64_t>(obj));
    case ParamType::kBool:
      return py::bool_(f.Ref<bool>(obj));
    case ParamType::kString:
      return py::str(f.Ref<std::string>(obj));
    case ParamType::kVector:
    case ParamType::kMatrix:
      return VectorValue(static_cast<const double*>(f.address(obj)), f.rows, f.cols,
                         f.type == ParamType::kMatrix);
    case ParamType::kEnum: {
      const int value = f.get_enum(object);
      for (const EnumOption& o : f.options) {
        if (o.value == value) return py::str(o.name);
      }
      return py::none();
    }
    case ParamType::kSection:
      return SectionToDict(*f.section, f.address(obj));
    case ParamType::kPreset: {
      py::dict d;
      d[py::str(f.selector)] = f.preset_name(object);
      d.attr("update")(SectionToDict(*f.section, f.address(obj)));
      return d;
    }
    case ParamType::kKind: {
      const auto& value = *static_cast<const ParamsValue*>(f.address(obj));
      py::dict d;
      d[py::str(f.selector)] = value.info().written_name;
      d.attr("update")(SectionToDict(*value.info().schema, value.data()));
      return d;
    }
    case ParamType::kKindList: {
      py::list out;
      const std::size_t n = f.list_size(object);
      for (std::size_t i = 0; i < n; ++i) {
        const ParamsValue& value = *f.list_at(obj, i);
        py::dict d;
        d[py::str(f.selector)] = value.info().written_name;
        d.attr("update")(SectionToDict(*value.info().schema, value.data()));
        out.append(std::move(d));
      }
      return out;
    }
  }
  return py::none();
}

py::dict SectionToDict(const ParamSchema& schema, const void* object) {
  py::dict d;
  for (const ParamField& f : schema.fields()) d[py::str(f.key)] = FieldToPython(f, object);
  return d;
}

// Runs `body`, turning the config layer's ConfigError into rotorlab.ConfigError.
template <class F>
auto Checked(F&& body) {
  try {
    return body();
  } catch (const ConfigError& e) {
    RaiseConfigError(e.what());
  }
}

ScenarioHandle LoadHandle(const std::string& source, const std::vector<std::string>& overrides,
                          const std::string& controller) {
  return Checked([&] {
    ScenarioHandle h;
    h.source = source;
    h.overrides = overrides;
    h.params = LoadScenarioWithController(source, controller, overrides);
    return h;
  });
}

}  // namespace

py::object JsonToPython(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(value.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(value.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(value.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(value.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(value.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const auto& v : value) out.append(JsonToPython(v));
      return out;
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (const auto& [k, v] : value.items()) out[py::str(k)] = JsonToPython(v);
      return out;
    }
    default:
      break;
  }
  return py::none();
}

py::dict ScenarioToDict(const ScenarioParams& scenario) {
  return SectionToDict(SchemaOf<ScenarioParams>(), &scenario);
}

py::object& ConfigErrorType() {
  static py::object type;
  return type;
}

py::object& ControllerErrorType() {
  static py::object type;
  return type;
}

void RaiseConfigError(const std::string& message) {
  PyErr_SetString(ConfigErrorType().ptr(), message.c_str());
  throw py::error_already_set();
}

}  // namespace rotorlab::python

PYBIND11_MODULE(_rotorlab, m) {
  using namespace rotorlab;
  using namespace rotorlab::python;
  m.doc() = "rotorlab's C++ core (use the rotorlab package, docs/python.md)";
  m.attr("__version__") = std::string(VersionString());

  // Created once and kept for the life of the process (they are module attributes too).
  ConfigErrorType() = py::reinterpret_steal<py::object>(
      PyErr_NewExceptionWithDoc("rotorlab.ConfigError",
                                "Bad input: a scenario, experiment, override or argument that "
                                "rotorlab refuses. The message is the CLI's one line.",
                                PyExc_ValueError, nullptr));
  ControllerErrorType() = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "rotorlab.ControllerError",
      "A Python controller failed inside a run (an exception, a wrong shape or a non-finite "
      "output); the message names the controller and the Python error.",
      PyExc_RuntimeError, nullptr));
  m.attr("ConfigError") = ConfigErrorType();
  m.attr("ControllerError") = ControllerErrorType();

  RegisterPythonControllerKind();

  py::class_<ScenarioHandle>(m, "ScenarioCore")
      .def_readonly("source", &ScenarioHandle::source)
      .def_readonly("overrides", &ScenarioHandle::overrides)
      .def_property_readonly("name", [](const ScenarioHandle& h) { return h.params.name; })
      .def_property_readonly("seed", [](const ScenarioHandle& h) { return h.params.seed; })
      .def_property_readonly("controller",
                             [](const ScenarioHandle& h) { return h.params.controller.name(); })
      .def("to_yaml", [](const ScenarioHandle& h) { return DumpScenarioYaml(h.params); })
      .def("to_dict", [](const ScenarioHandle& h) { return ScenarioToDict(h.params); })
      .def("with_controller", [](const ScenarioHandle& h, const std::string& controller) {
        return LoadHandle(h.source, h.overrides, controller);
      });

  m.def(
      "load_scenario",
      [](const std::string& source, const std::vector<std::string>& overrides) {
        return LoadHandle(source, overrides, "");
      },
      py::arg("source"), py::arg("overrides"));

  m.def("scenario_names", [] {
    std::vector<std::string> names;
    for (const auto& b : BuiltinScenarios()) names.emplace_back(b.name);
    return names;
  });
  m.def("experiment_names", [] {
    std::vector<std::string> names;
    for (const auto& b : BuiltinExperiments()) names.emplace_back(b.name);
    return names;
  });
  m.def("controller_names", [] {
    std::vector<std::string> names;
    for (const ControllerKind* k : ControllerKinds()) names.push_back(k->name);
    return names;
  });

  m.def(
      "load_plugin",
      [](const std::string& path) {
        try {
          const LoadedPlugin& p = LoadPlugin(path);
          return p.kinds;
        } catch (const PluginError& e) {
          RaiseConfigError(e.what());
        }
      },
      py::arg("path"));

  m.def(
      "report",
      [](const std::string& dir, int jobs, bool viewer) {
        if (jobs < 0)
          RaiseConfigError(fmt::format("jobs: {} must be at least 0 (0 = all cores)", jobs));
        try {
          py::gil_scoped_release release;
          report::ReportOptions options;
          options.jobs = jobs;
          std::string page;
          if (viewer) {
            try {
              page = report::FormatViewerPage(dir, {}, nullptr);
              options.viewer = "view.html";
              options.also_write.emplace_back("view.html", page);
            } catch (const std::exception&) {
              page.clear();  // no traced runs (or no three.js): no viewer
              options.viewer.clear();
            }
          }
          const report::ReportSummary s = report::WriteReport(dir, options);
          return s.html.string();
        } catch (const report::ReportInputError& e) {
          RaiseConfigError(fmt::format("rotorlab report: {}", e.what()));
        } catch (const io::FolderRefused& e) {
          RaiseConfigError(fmt::format("rotorlab report: {}", e.what()));
        }
      },
      py::arg("dir"), py::arg("jobs") = 0, py::arg("viewer") = true);

  DefineController(m);
  DefineEnv(m);
}
