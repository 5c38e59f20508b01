// The glint Python module (docs/python.md): the CLI's pipeline — load → validate → instantiate →
// commit → render → output — called from Python, through the same library functions that
// src/cli/main.cpp calls, in the same order. Like all library code it neither prints nor exits
// (ARCHITECTURE.md): glint's errors become glint.Error carrying its "file:line:col: error: ..."
// text, and its log lines are kept in Scene.log.
#include "glint/core/error.h"
#include "glint/core/install_paths.h"
#include "glint/core/log.h"
#include "glint/image/compare.h"
#include "glint/image/output.h"
#include "glint/image/working_space.h"
#include "glint/io/pov_import.h"
#include "glint/plugin/registry.h"
#include "glint/render/render_scene.h"
#include "glint/render/renderer.h"
#include "glint/scene/image_overrides.h"
#include "glint/scene/scene_desc.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace py = pybind11;

namespace {

// glint.Error, a RuntimeError subclass; created once when the module is imported.
PyObject* g_error_type = nullptr;

const char* kind_name(glint::ErrorKind kind) {
    switch (kind) {
    case glint::ErrorKind::render:
        return "render";
    case glint::ErrorKind::scene:
        return "scene";
    case glint::ErrorKind::missing_file:
        return "missing_file";
    case glint::ErrorKind::output:
        return "output";
    case glint::ErrorKind::resource:
        return "resource";
    case glint::ErrorKind::interrupted:
        return "interrupted";
    }
    return "render";
}

// Keeps what library code logs (load warnings, defaults chosen) for Scene.log.
class ListLogger final : public glint::Logger {
  public:
    void log(glint::LogLevel level, const std::string& message) override {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_lines.push_back((level == glint::LogLevel::warning ? "warning: " : "") + message);
    }
    void add_warning(const std::string& message) { log(glint::LogLevel::warning, message); }
    std::vector<std::string> lines() const {
        std::lock_guard<std::mutex> lock(m_mutex);
        return m_lines;
    }

  private:
    mutable std::mutex m_mutex;
    std::vector<std::string> m_lines;
};

// A loaded and validated scene with the plugins it names (stages load, validate, instantiate);
// render() commits and renders it. The registry outlives every render scene built from it.
class Scene {
  public:
    Scene(const std::string& path, const std::vector<std::string>& overrides,
          const std::string& preset, const std::optional<std::string>& ocio, double frame,
          std::optional<int> width, std::optional<int> height)
        : m_path(path), m_ocio(glint::ocio_config_path(ocio.value_or(""))),
          m_registry(std::make_unique<glint::PluginRegistry>(glint::default_plugin_dirs())) {
        glint::PovOptions pov; // for .pov scenes, as the CLI fills it from its options
        pov.frame = frame;
        if (width) pov.width = *width;
        if (height) pov.height = *height;
        m_scene =
            glint::load_scene(path, overrides, *m_registry, frame, nullptr, &m_log, preset, pov);
        glint::apply_image_overrides(m_scene.image, glint::ImageOverrides{width, height, {}},
                                     "glint.load(width, height)");
    }

    py::array_t<float> render(std::optional<int> spp, std::optional<int> width,
                              std::optional<int> height, int threads, std::uint32_t seed) {
        glint::SceneDesc scene = m_scene;
        glint::apply_image_overrides(scene.image, glint::ImageOverrides{width, height, spp},
                                     "Scene.render(width, height, spp)");
        if (threads < 0)
            throw glint::Error(glint::ErrorKind::scene,
                               "Scene.render(threads): expected 0 (all cores) or more, got " +
                                   std::to_string(threads));
        glint::RenderResult result;
        {
            // Rendering touches no Python object: other Python threads run meanwhile.
            py::gil_scoped_release release;
            auto render_scene = glint::build_render_scene(
                scene, *m_registry, glint::accel_options_for(scene.quality), m_ocio);
            for (const std::string& warning : render_scene->warnings) m_log.add_warning(warning);
            glint::RenderOptions options;
            options.threads = threads;
            options.seed = seed;
            result = glint::render(*render_scene, options);
            // What the CLI writes: the film decoded from the scene's working space to linear.
            glint::decode_working_space(result.film, scene.image);
        }
        const glint::RenderStats& st = result.stats;
        if (st.nonfinite_samples > 0)
            m_log.add_warning(std::to_string(st.nonfinite_samples) +
                              " non-finite samples discarded, first at pixel (" +
                              std::to_string(st.first_nonfinite_x) + ", " +
                              std::to_string(st.first_nonfinite_y) + ")");
        return to_array(result.film);
    }

    static py::array_t<float> to_array(const glint::Film& film) {
        py::array_t<float> out({static_cast<py::ssize_t>(film.height),
                                static_cast<py::ssize_t>(film.width), py::ssize_t{3}});
        std::memcpy(out.mutable_data(), film.rgb.data(), film.rgb.size() * sizeof(float));
        return out;
    }

    const std::string& path() const { return m_path; }
    const glint::SceneDesc& desc() const { return m_scene; }
    const std::string& ocio() const { return m_ocio; }
    std::vector<std::string> log() const { return m_log.lines(); }
    std::vector<std::string> plugins() const { return m_registry->loaded_files(); }

  private:
    std::string m_path;
    std::string m_ocio;
    ListLogger m_log;
    std::unique_ptr<glint::PluginRegistry> m_registry;
    glint::SceneDesc m_scene;
};

// An (H, W, 3) array as a film; anything else is a glint.Error naming what it got.
glint::Film to_film(const py::array_t<float, py::array::c_style | py::array::forcecast>& a) {
    if (a.ndim() != 3 || a.shape(2) != 3 || a.shape(0) < 1 || a.shape(1) < 1) {
        std::string shape;
        for (py::ssize_t i = 0; i < a.ndim(); ++i)
            shape += (i ? ", " : "") + std::to_string(a.shape(i));
        throw glint::Error(glint::ErrorKind::scene,
                           "glint.write: expected an array of shape (height, width, 3), got (" +
                               shape + ")");
    }
    glint::Film film(static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)));
    std::memcpy(film.rgb.data(), a.data(), film.rgb.size() * sizeof(float));
    return film;
}

void write_array(const py::array_t<float, py::array::c_style | py::array::forcecast>& image,
                 const std::string& path, bool half, const std::string& display,
                 const std::string& view, const std::optional<std::string>& ocio,
                 const std::map<std::string, std::string>& metadata) {
    const glint::Film film = to_film(image);
    glint::OutputSettings settings;
    settings.half_float = half;
    settings.color =
        glint::ColorSettings{glint::ocio_config_path(ocio.value_or("")), display, view};
    settings.metadata = metadata;
    py::gil_scoped_release release;
    glint::write_image(film, path, settings);
}

py::array_t<float> read_array(const std::string& path, const std::optional<std::string>& ocio) {
    return Scene::to_array(
        glint::read_linear_image(path, glint::ocio_config_path(ocio.value_or(""))));
}

} // namespace

PYBIND11_MODULE(glint, m) {
    m.doc() = "glint ray tracer: load a scene, render it into a NumPy array, write EXR/PNG "
              "(docs/python.md)";
    m.attr("__version__") = GLINT_VERSION_STRING;

    g_error_type = PyErr_NewExceptionWithDoc(
        "glint.Error",
        "A glint error: str(e) is glint's message (\"file:line:col: error: ...\", one line per "
        "diagnostic); e.kind is its category (scene, missing_file, output, render, resource, "
        "interrupted) and e.diagnostics the lines.",
        PyExc_RuntimeError, nullptr);
    m.attr("Error") = py::handle(g_error_type);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const glint::Error& e) {
            py::list lines;
            for (const glint::Diagnostic& d : e.diagnostics()) lines.append(d.format());
            py::object error = py::handle(g_error_type)(e.what());
            error.attr("kind") = kind_name(e.kind());
            error.attr("diagnostics") = lines;
            PyErr_SetObject(g_error_type, error.ptr());
        }
    });

    py::class_<Scene>(m, "Scene", "A loaded, validated scene (glint.load)")
        .def("render", &Scene::render, py::arg("spp") = py::none(), py::arg("width") = py::none(),
             py::arg("height") = py::none(), py::arg("threads") = 0, py::arg("seed") = 0,
             "Renders the scene; returns a float32 array of shape (height, width, 3), "
             "scene-linear, the pixels `glint render` writes to EXR. spp, width and height "
             "override the scene's image settings (--spp, --width, --height); threads=0 uses "
             "every core.")
        .def_property_readonly("path", &Scene::path)
        .def_property_readonly("width", [](const Scene& s) { return s.desc().image.width; })
        .def_property_readonly("height", [](const Scene& s) { return s.desc().image.height; })
        .def_property_readonly("spp",
                               [](const Scene& s) { return s.desc().image.samples_per_pixel; })
        .def_property_readonly("integrator",
                               [](const Scene& s) { return s.desc().integrator.type; })
        .def_property_readonly("shape_count", [](const Scene& s) { return s.desc().shapes.size(); })
        .def_property_readonly("light_count", [](const Scene& s) { return s.desc().lights.size(); })
        .def_property_readonly("input_files", [](const Scene& s) { return s.desc().input_files; })
        .def_property_readonly("ocio_config", &Scene::ocio)
        .def_property_readonly("plugins", &Scene::plugins, "Plugin files loaded for the scene")
        .def_property_readonly("log", &Scene::log, "What loading and rendering logged");

    m.def(
        "load",
        [](const std::string& path, const std::vector<std::string>& set, const std::string& preset,
           const std::optional<std::string>& ocio, double frame, std::optional<int> width,
           std::optional<int> height) {
            return std::make_unique<Scene>(path, set, preset, ocio, frame, width, height);
        },
        py::arg("path"), py::arg("set") = std::vector<std::string>{}, py::arg("preset") = "",
        py::arg("ocio") = py::none(), py::arg("frame") = 0.0, py::arg("width") = py::none(),
        py::arg("height") = py::none(),
        "Loads and validates a scene (.yaml, .json, .gltf/.glb, .pov) as `glint render` does: "
        "set=[\"camera.fov=30\"] are --set overrides, preset a --preset, frame the frame "
        "number; width/height are --width/--height (a .pov scene needs them at load). "
        "Raises glint.Error with every error of the file.");
    m.def("write", &write_array, py::arg("image"), py::arg("path"), py::arg("half") = false,
          py::arg("display") = "", py::arg("view") = "", py::arg("ocio") = py::none(),
          py::arg("metadata") = std::map<std::string, std::string>{},
          "Writes an (height, width, 3) scene-linear array through glint's output code: .exr "
          "as it is (half=True for half floats), .png/.jpg/.tif through the OCIO display/view "
          "transform; metadata are string attributes (glint:<key> in EXR).");
    m.def("read", &read_array, py::arg("path"), py::arg("ocio") = py::none(),
          "Reads an image as scene-linear RGB, an array of shape (height, width, 3) (as glint "
          "diff reads it).");
    m.def("shipped_ocio_config", &glint::shipped_ocio_config,
          "The OCIO config installed with this glint");
    m.def("plugin_dirs", &glint::default_plugin_dirs,
          "The folders plugins are loaded from ($GLINT_PLUGIN_PATH, then glint's own)");
}
