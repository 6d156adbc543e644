// glance._glance: the Python binding of libglance (docs/PYTHON.md). The package glance
// (python/glance/__init__.py) re-exports it and adds the few functions written in Python.
//
// Every Fresnel form takes any array numpy can make (any strides, 0 included, any order, 0-d,
// empty) with numpy's broadcasting, once for float64 and once for float32 (a float32 input gives
// float32 out, anything else float64), and reads it where it lies: an input is never expanded to
// the broadcast shape, only the result has that shape. Every argument is checked against the
// registry's range (glance/fresnel/fresnel.h, as `glance fresnel` checks its options): a value outside
// it, NaN included, is a ValueError naming the argument and the range, so every result is a
// reflectance in [0, 1]. Environment, Scene and render wrap the library's objects; render's
// keyword arguments are the rows of the library's options table (glance/options/options.h) that the
// Python front end takes, given as typed values (numbers, tuples, str), so their defaults, ranges,
// messages and the docstring are the program's. glance::Error becomes ValueError (a bad
// value) or OSError (a file), one line made printable (glance::printable) as the CLI prints it.
// Loads and renders run on a worker thread while this one polls for Ctrl-C (KeyboardInterrupt).
// Colour with alpha is premultiplied, in and out (render, render_layers, write_image), as the EXR.
#include "glance/env/env.h"
#include "glance/core/error.h"
#include "glance/io/file_access.h"
#include "glance/fresnel/fresnel.h"
#include "glance/fresnel/fresnel_model.h"
#include "glance/gl/gl.h"
#include "glance/image/image.h"
#include "glance/fresnel/materials.h"
#include "glance/options/options.h"
#include "glance/render/render.h"
#include "glance/scene/scene.h"
#include "glance/core/version.h"

#include <pthread.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sys/stat.h>

#include <array>
#include <atomic>
#include <chrono>
#include <climits>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

namespace py = pybind11;
namespace fr = glance::fresnel;
using namespace pybind11::literals;

namespace {

// ---- errors -------------------------------------------------------------------------------

/// Every message that reaches Python: one line, with whatever could act on a terminal made
/// visible by the printable the CLI prints its messages through (a file's ESC or BEL). path, the
/// file the call was given, is made printable first where the message quotes it, so that a
/// newline in its name is shown as \n rather than cut the message there; the message's own
/// further lines (some libraries' messages span several) are left off.
std::string one_line(std::string_view message, const std::string& path = {}) {
    std::string m(message);
    if (const std::string shown = glance::printable(path); !path.empty() && shown != path)
        for (std::size_t at = m.find(path); at != std::string::npos; at = m.find(path, at + shown.size()))
            m.replace(at, path.size(), shown);
    return glance::printable(glance::first_line(m));
}

/// A render's error as Python's user reads it: each field by the keyword that answers for it
/// ("camera position" is camera_pos=), one line.
std::string python_message(const glance::Error& e) {
    return one_line(glance::message_for(e, glance::front::python, [](std::string_view key) { return std::string(key); }));
}

/// glance.fresnel.reflectance's error: the fields are its arguments, the Fresnel model its model.
std::string registry_message(const glance::Error& e) {
    return one_line(glance::spell_error(e, [](std::string_view field) { return std::string(field == "fresnel" ? "model" : ""); }));
}

/// OSError: a file could not be read or written.
struct FileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Runs f; a glance::Error from a step that reads or writes path is an OSError unless it names
/// a field.
template <class F> auto reading(F&& f, const std::string& path = {}) {
    try {
        return f();
    } catch (const glance::Error& e) {
        if (!e.field().empty()) throw py::value_error(one_line(e.what(), path));
        throw FileError(one_line(e.what(), path));
    }
}

/// Text from a file (a material's name, a path) as a Python str: bytes that are not UTF-8 are
/// kept as os.fsdecode keeps them (surrogateescape) instead of failing the whole call.
py::str text(const std::string& s) {
    PyObject* o = PyUnicode_DecodeUTF8(s.data(), py::ssize_t(s.size()), "surrogateescape");
    if (!o) throw py::error_already_set();
    return py::reinterpret_steal<py::str>(o);
}

// ---- paths and the files read -----------------------------------------------------------

bool built_in(const std::string& name) {
    // load_scene's and load_environment's names that are not files (glance/scene/scene.h, glance/env/env.h).
    return name == "default" || glance::is_builtin_model(name);
}

/// A path argument as Python's open() takes it (str, bytes or os.PathLike, encoded as
/// os.fsencode does). A NUL is refused as open() refuses it: the C library would read the name
/// only up to it, and write_image('a.png\0.exr') would write EXR bytes to a.png.
std::string path_arg(const py::object& path, const char* name) {
    const std::string p = py::module_::import("os").attr("fsencode")(path).cast<std::string>();
    if (p.find('\0') != std::string::npos) throw py::value_error(std::string(name) + ": embedded null character");
    return p;
}

/// Refuses what is not a regular file before anything can block on it: a FIFO with no writer
/// would hold the load for good, a device or "-" (standard input) has no end the module could
/// wait for. A missing file is left to the loader, which says why it cannot open it.
void check_regular_file(const std::string& path) {
    if (built_in(path)) return;
    if (path == "-") throw FileError("-: standard input is not read by the Python module; give a file's path");
    struct stat st {};
    if (stat(path.c_str(), &st) != 0) return;
    glance::FileKind kind = glance::FileKind::Other;
    if (S_ISREG(st.st_mode)) return;
    if (S_ISDIR(st.st_mode))
        kind = glance::FileKind::Directory;
    else if (S_ISFIFO(st.st_mode))
        kind = glance::FileKind::Fifo;
    else if (S_ISCHR(st.st_mode))
        kind = glance::FileKind::CharDevice;
    else if (S_ISBLK(st.st_mode))
        kind = glance::FileKind::BlockDevice;
    else if (S_ISSOCK(st.st_mode))
        kind = glance::FileKind::Socket;
    throw FileError(glance::printable(path) + ": is " + std::string(glance::describe(kind)) +
                    ", not a regular file (the Python module reads regular files only)");
}

/// Every file a Scene or Environment of this process was made from (canonical paths, so that a
/// later chdir does not move them): write_image must not replace one, as `glance render -o`
/// must not replace its inputs.
struct InputFiles {
    std::mutex mutex;
    std::set<std::string> paths;
};
InputFiles& input_files() {
    static InputFiles* files = new InputFiles; // never destroyed: nothing of it to tear down at exit
    return *files;
}

void remember_inputs(const std::vector<std::string>& files) {
    InputFiles& in = input_files();
    const std::lock_guard<std::mutex> lock(in.mutex);
    for (const std::string& f : files) {
        if (f.empty() || f == "-" || built_in(f)) continue;
        char* real = realpath(f.c_str(), nullptr);
        in.paths.insert(real ? std::string(real) : f);
        std::free(real);
    }
}

void check_not_an_input(const std::string& output) {
    std::vector<std::string> inputs;
    {
        InputFiles& in = input_files();
        const std::lock_guard<std::mutex> lock(in.mutex);
        inputs.assign(in.paths.begin(), in.paths.end());
    }
    reading(
        [&] {
            glance::check_not_an_input(output, inputs);
            return 0;
        },
        output);
}

// ---- loads on a worker thread -----------------------------------------------------------------

/// Loads that were left running after a Ctrl-C: the process waits for them at exit
/// (wait_for_loads, from glance/__init__.py's atexit), so none is still using the library while
/// its statics are destroyed.
std::atomic<int> pending_loads{0};

/// The workers a Ctrl-C left running, joined at exit (wait_for_loads) so that none outlives the
/// library's static objects; a child made by fork() has none of them.
struct AbandonedLoads {
    std::mutex mutex;
    std::vector<std::thread> threads;
};
AbandonedLoads& abandoned() {
    static AbandonedLoads* a = [] {
        auto* made = new AbandonedLoads; // never destroyed: the atfork handler may run at any time
        pthread_atfork(nullptr, nullptr, [] {
            // In the child the threads do not exist: their handles are dropped unjoined (leaked,
            // as joining or detaching them there would name threads of the parent).
            AbandonedLoads& self = abandoned();
            new std::vector<std::thread>(std::move(self.threads));
            self.threads.clear(); // moved from: empty it for certain
            pending_loads = 0;
        });
        return made;
    }();
    return *a;
}

/// Runs load() on a thread of its own while this one waits without the GIL, taking it back
/// every 50 ms to let Python see a signal: Ctrl-C raises KeyboardInterrupt at once. A load cannot
/// be cancelled, so the worker is then left to finish alone: it owns its inputs (load is moved
/// into it) and its result (a shared state that outlives this call), and nothing of Python.
template <class Result, class Load> Result load_on_worker(Load load) {
    struct State {
        std::mutex mutex;
        std::condition_variable finished;
        bool done = false;
        std::optional<Result> result;
        std::exception_ptr failure;
    };
    auto state = std::make_shared<State>();
    (void)abandoned(); // its fork handler installed before the first worker exists
    ++pending_loads;
    std::thread worker;
    try {
        worker = std::thread([state, load = std::move(load)]() mutable {
            std::optional<Result> result;
            std::exception_ptr failure;
            try {
                result.emplace(load());
            } catch (...) {
                failure = std::current_exception();
            }
            {
                const std::lock_guard<std::mutex> lock(state->mutex);
                state->result = std::move(result);
                state->failure = failure;
                state->done = true;
            }
            state->finished.notify_all();
            state.reset(); // an abandoned result is freed here, before the count says it is done
            --pending_loads;
        });
    } catch (...) {
        --pending_loads;
        throw;
    }
    try {
        py::gil_scoped_release release;
        std::unique_lock<std::mutex> lock(state->mutex);
        while (!state->finished.wait_for(lock, std::chrono::milliseconds(50), [&] { return state->done; })) {
            lock.unlock();
            {
                py::gil_scoped_acquire acquire;
                if (PyErr_CheckSignals() != 0) throw py::error_already_set();
            }
            lock.lock();
        }
    } catch (...) {
        // Interrupted: the worker finishes alone and is joined at exit.
        AbandonedLoads& a = abandoned();
        const std::lock_guard<std::mutex> lock(a.mutex);
        a.threads.push_back(std::move(worker));
        throw;
    }
    worker.join(); // it has signalled done: only its last lines remain
    if (state->failure) std::rethrow_exception(state->failure);
    return std::move(*state->result);
}

/// At exit: waits for the loads a Ctrl-C left running (a second Ctrl-C stops waiting), then
/// joins their threads, so that none is still running when the library's statics are destroyed.
void wait_for_loads() {
    py::gil_scoped_release release;
    while (pending_loads > 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        py::gil_scoped_acquire acquire;
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
    AbandonedLoads& a = abandoned();
    std::vector<std::thread> threads;
    {
        const std::lock_guard<std::mutex> lock(a.mutex);
        threads.swap(a.threads);
    }
    for (std::thread& t : threads) t.join(); // each past its last use of the library
}

// ---- arrays in: any array numpy can make, read where it lies ------------------------------------

/// One array argument: numpy's own conversion of it to T (the array itself when it already is
/// T), after every axis of stride 0 (np.broadcast_to, a broadcast view) is cut to length 1, so a
/// conversion copies only the distinct values and a 0-stride input of any length costs nothing.
/// data may have any strides, negative included; shape is the argument's own.
template <class T> struct Operand {
    py::array data;
    std::vector<py::ssize_t> shape;
};

template <class T> Operand<T> operand(const py::handle& x, const char* name) {
    const py::module_ np = py::module_::import("numpy");
    py::array a = np.attr("asarray")(x);
    const char kind = a.dtype().kind();
    if (kind == 'c') throw py::type_error(std::string(name) + ": a real number or array is needed, not a complex one");
    if (kind != 'b' && kind != 'i' && kind != 'u' && kind != 'f' && kind != 'O')
        throw py::type_error(std::string(name) + ": numbers are needed, not an array of dtype " +
                             glance::printable(py::str(a.dtype()).cast<std::string>()));
    Operand<T> op;
    op.shape.assign(a.shape(), a.shape() + a.ndim());
    std::vector<py::ssize_t> cut = op.shape, strides(a.strides(), a.strides() + a.ndim());
    bool broadcast = false;
    for (std::size_t d = 0; d < cut.size(); ++d)
        if (strides[d] == 0 && cut[d] > 1) cut[d] = 1, broadcast = true;
    if (broadcast) a = py::array(a.dtype(), cut, strides, a.data(), a); // a view of the same bytes
    a = np.attr("asarray")(a, "dtype"_a = py::dtype::of<T>());
    if (!(a.flags() & py::detail::npy_api::NPY_ARRAY_ALIGNED_)) a = a.attr("copy")();
    op.data = std::move(a);
    return op;
}

std::string shape_text(const std::vector<py::ssize_t>& shape) {
    return py::str(py::tuple(py::cast(shape))).cast<std::string>();
}

/// numpy's broadcasting of the arguments' shapes, with its message.
std::vector<py::ssize_t> broadcast_shape(const std::vector<const std::vector<py::ssize_t>*>& shapes) {
    std::size_t nd = 0;
    for (const auto* s : shapes) nd = std::max(nd, s->size());
    std::vector<py::ssize_t> out(nd, 1);
    for (const auto* s : shapes)
        for (std::size_t i = 0; i < s->size(); ++i) {
            py::ssize_t& o = out[nd - s->size() + i];
            const py::ssize_t n = (*s)[i];
            if (n == o || n == 1) continue;
            if (o != 1) {
                std::string text;
                for (const auto* t : shapes) {
                    if (!text.empty()) text += ' ';
                    text += shape_text(*t);
                }
                throw py::value_error("operands could not be broadcast together with shapes " + text);
            }
            o = n;
        }
    return out;
}

/// Where an operand's elements lie along each axis of a shape of nd axes: its first byte and a
/// step per axis (0 where it is broadcast).
struct Strided {
    const char* data = nullptr;
    std::vector<py::ssize_t> step;
};

template <class T> Strided strided(const Operand<T>& op, std::size_t nd) {
    Strided s{static_cast<const char*>(op.data.data()), std::vector<py::ssize_t>(nd, 0)};
    const std::size_t first = nd - std::size_t(op.data.ndim());
    for (py::ssize_t d = 0; d < op.data.ndim(); ++d)
        s.step[first + std::size_t(d)] = op.data.shape(d) == 1 ? 0 : op.data.strides(d);
    return s;
}

template <class T> T load(const char* at) {
    T v;
    std::memcpy(&v, at, sizeof v);
    return v;
}

/// Calls f(j, at) for every element of shape in C order, j its index in a C-contiguous result
/// and at[k] where operand k's value for it lies. Python may interrupt (Ctrl-C) every 2^20.
template <std::size_t N, class F>
void for_each(const std::vector<py::ssize_t>& shape, const std::array<Strided, N>& in, F&& f) {
    std::size_t total = 1;
    for (const py::ssize_t n : shape) total *= std::size_t(n);
    if (total == 0) return;
    const std::size_t nd = shape.size();
    const std::size_t inner = nd ? std::size_t(shape[nd - 1]) : 1;
    std::array<py::ssize_t, N> inner_step{};
    std::array<const char*, N> row{};
    for (std::size_t k = 0; k < N; ++k) inner_step[k] = nd ? in[k].step[nd - 1] : 0, row[k] = in[k].data;
    std::vector<py::ssize_t> index(nd, 0);
    std::size_t since_check = 0;
    for (std::size_t j = 0; j < total;) {
        std::array<const char*, N> at = row;
        for (std::size_t i = 0; i < inner; ++i, ++j) {
            f(j, at);
            for (std::size_t k = 0; k < N; ++k) at[k] += inner_step[k];
        }
        if ((since_check += inner) >= (std::size_t(1) << 20)) {
            since_check = 0;
            if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        }
        // The next row: the last axis but one counts up, carrying into the axes before it.
        for (std::size_t d = nd > 0 ? nd - 1 : 0; d-- > 0;) {
            for (std::size_t k = 0; k < N; ++k) row[k] += in[k].step[d];
            if (++index[d] < shape[d]) break;
            for (std::size_t k = 0; k < N; ++k) row[k] -= in[k].step[d] * shape[d];
            index[d] = 0;
        }
    }
}

// ---- Fresnel: every argument in the registry's range, every result a reflectance ----------

/// The range of each kind of argument: fresnel.h's, the ones `glance fresnel` and render check
/// (cos_i in [-1, 1], eta in [0.001, 1000], k in [0, 1000], f0 in [0, 0.996008], f90 and tint in
/// [0, 1]). Over them every form gives a finite value in [0, 1] (tests/fresnel sweeps the edges).
enum class Domain { Cos, Eta, K, F0, F90, Tint };

struct Arg {
    const char* name;
    Domain domain;
};

void check_value(const Arg& arg, double v) {
    try {
        switch (arg.domain) {
        case Domain::Cos:
            fr::detail::check_range(v, -1.0, 1.0, arg.name, "[-1, 1]");
            break;
        case Domain::Eta:
            fr::check_eta(v, arg.name);
            break;
        case Domain::K:
            fr::check_k(v, arg.name);
            break;
        case Domain::F0:
            fr::check_f0(v, arg.name);
            break;
        case Domain::F90:
            fr::check_f90(v, arg.name);
            break;
        case Domain::Tint:
            fr::check_tint(v, arg.name);
            break;
        }
    } catch (const glance::Error& e) {
        throw py::value_error(one_line(e.what()));
    }
}

/// The range of a domain, as check_value checks it (a value outside goes there for the message).
std::array<double, 2> bounds(Domain d) {
    switch (d) {
    case Domain::Cos:
        return {-1.0, 1.0};
    case Domain::Eta:
        return {fr::kMinEta, fr::kMaxEta};
    case Domain::K:
        return {0.0, fr::kMaxK};
    case Domain::F0:
        return {0.0, fr::kMaxF0};
    case Domain::F90:
        return {0.0, fr::kMaxF90};
    case Domain::Tint:
        return {0.0, fr::kMaxTint};
    }
    return {0.0, 0.0};
}

/// Every value an operand holds (its distinct ones: a broadcast axis is read once) in arg's range.
template <class T> void check_operand(const Operand<T>& op, const Arg& arg) {
    const std::vector<py::ssize_t> own(op.data.shape(), op.data.shape() + op.data.ndim());
    Strided s{static_cast<const char*>(op.data.data()),
              std::vector<py::ssize_t>(op.data.strides(), op.data.strides() + op.data.ndim())};
    const auto [lo, hi] = bounds(arg.domain);
    for_each<1>(own, {s}, [&](std::size_t, const std::array<const char*, 1>& at) {
        const double v = double(load<T>(at[0]));
        if (!(v >= lo && v <= hi)) check_value(arg, v);
    });
}

/// kernel over the broadcast arguments: a C-contiguous array of their broadcast shape, or a
/// Python float when every argument is a scalar (0-d).
template <class T, std::size_t N, class Kernel>
py::object apply_form(const std::array<Arg, N>& spec, const std::array<py::handle, N>& args, const Kernel& kernel) {
    std::array<Operand<T>, N> ops;
    for (std::size_t k = 0; k < N; ++k) ops[k] = operand<T>(args[k], spec[k].name);
    for (std::size_t k = 0; k < N; ++k) check_operand(ops[k], spec[k]);
    std::vector<const std::vector<py::ssize_t>*> shapes;
    for (const Operand<T>& op : ops) shapes.push_back(&op.shape);
    const std::vector<py::ssize_t> shape = broadcast_shape(shapes);
    py::array_t<T> out(shape);
    T* o = out.mutable_data();
    std::array<Strided, N> in;
    for (std::size_t k = 0; k < N; ++k) in[k] = strided(ops[k], shape.size());
    for_each<N>(shape, in, [&](std::size_t j, const std::array<const char*, N>& at) {
        std::array<T, N> v;
        for (std::size_t k = 0; k < N; ++k) v[k] = load<T>(at[k]);
        o[j] = std::apply(kernel, v);
    });
    if (shape.empty()) return py::float_(double(o[0]));
    return out;
}

/// A domain's range as the docstrings state it.
const char* range_text(Domain d) {
    switch (d) {
    case Domain::Cos:
        return "[-1, 1]";
    case Domain::Eta:
        return "[0.001, 1000]";
    case Domain::K:
        return "[0, 1000]";
    case Domain::F0:
        return "[0, 0.996008]";
    case Domain::F90:
    case Domain::Tint:
        return "[0, 1]";
    }
    return "";
}

template <class T, std::size_t N, class Kernel>
void def_form(py::module_& m, const std::string& name, const std::array<Arg, N>& spec, Kernel kernel,
              const std::string& what) {
    // The docstring says each argument's range (glance.fresnel shows its last line as the doc).
    std::string doc = what + " Any arrays, broadcast;";
    for (std::size_t k = 0; k < N; ++k)
        doc += std::string(k ? "," : "") + " " + spec[k].name + " in " + range_text(spec[k].domain);
    doc += ", else ValueError (NaN is in no range).";
    if constexpr (N == 1)
        m.def(
            name.c_str(), [spec, kernel](const py::object& a) { return apply_form<T, N>(spec, {a}, kernel); },
            py::arg(spec[0].name), doc.c_str());
    else if constexpr (N == 2)
        m.def(
            name.c_str(),
            [spec, kernel](const py::object& a, const py::object& b) {
                return apply_form<T, N>(spec, {a, b}, kernel);
            },
            py::arg(spec[0].name), py::arg(spec[1].name), doc.c_str());
    else
        m.def(
            name.c_str(),
            [spec, kernel](const py::object& a, const py::object& b, const py::object& c) {
                return apply_form<T, N>(spec, {a, b, c}, kernel);
            },
            py::arg(spec[0].name), py::arg(spec[1].name), py::arg(spec[2].name), doc.c_str());
}

constexpr Arg kCos{"cos_i", Domain::Cos}, kEta{"eta", Domain::Eta}, kK{"k", Domain::K}, kF0{"f0", Domain::F0},
    kF90{"f90", Domain::F90}, kTint{"tint", Domain::Tint};

template <class T> void def_forms(py::module_& m, const std::string& suffix) {
    using A1 = std::array<Arg, 1>;
    using A2 = std::array<Arg, 2>;
    using A3 = std::array<Arg, 3>;
    def_form<T>(
        m, "dielectric" + suffix, A2{kCos, kEta}, [](T c, T eta) { return fr::dielectric(c, eta); },
        "dielectric(cos_i, eta): unpolarised reflectance (s + p) / 2 of a dielectric, exact (Snell's law, "
        "total internal reflection).");
    def_form<T>(
        m, "_dielectric_s" + suffix, A2{kCos, kEta}, [](T c, T eta) { return fr::dielectric_sp(c, eta).s; },
        "s of dielectric_sp.");
    def_form<T>(
        m, "_dielectric_p" + suffix, A2{kCos, kEta}, [](T c, T eta) { return fr::dielectric_sp(c, eta).p; },
        "p of dielectric_sp.");
    def_form<T>(
        m, "refracted_cos" + suffix, A2{kCos, kEta}, [](T c, T eta) { return fr::refracted_cos(c, eta); },
        "refracted_cos(cos_i, eta): cosine of the refracted angle by Snell's law (0 past the critical angle).");
    def_form<T>(
        m, "cook_torrance" + suffix, A2{kCos, kEta}, [](T c, T eta) { return fr::cook_torrance(c, eta); },
        "cook_torrance(cos_i, eta): Cook and Torrance's closed form (1982), g = sqrt(eta^2 + c^2 - 1).");
    def_form<T>(
        m, "_schlick2" + suffix, A2{kF0, kCos}, [](T f0, T c) { return fr::schlick(f0, c); }, "schlick(f0, cos_i).");
    def_form<T>(
        m, "_schlick3" + suffix, A3{kF0, kF90, kCos}, [](T f0, T f90, T c) { return fr::schlick(f0, f90, c); },
        "schlick(f0, f90, cos_i).");
    def_form<T>(
        m, "schlick_dielectric" + suffix, A2{kCos, kEta}, [](T c, T eta) { return fr::schlick_dielectric(c, eta); },
        "schlick_dielectric(cos_i, eta): Schlick's approximation with F0 = f0_from_ior(eta), and total "
        "internal reflection.");
    def_form<T>(
        m, "_conductor" + suffix, A3{kCos, kEta, kK}, [](T c, T eta, T k) { return fr::conductor(c, eta, k); },
        "conductor(cos_i, eta, k).");
    def_form<T>(
        m, "_conductor_s" + suffix, A3{kCos, kEta, kK}, [](T c, T eta, T k) { return fr::conductor_sp(c, eta, k).s; },
        "s of conductor_sp.");
    def_form<T>(
        m, "_conductor_p" + suffix, A3{kCos, kEta, kK}, [](T c, T eta, T k) { return fr::conductor_sp(c, eta, k).p; },
        "p of conductor_sp.");
    def_form<T>(
        m, "f0_from_ior" + suffix, A1{kEta}, [](T eta) { return fr::f0_from_ior(eta); },
        "f0_from_ior(eta): reflectance at normal incidence, ((eta - 1) / (eta + 1))^2, in [0, 0.996008].");
    def_form<T>(
        m, "ior_from_f0" + suffix, A1{kF0}, [](T f0) { return fr::ior_from_f0(f0); },
        "ior_from_f0(f0): the eta >= 1 whose F0 is f0, in [1, 1000].");
    def_form<T>(
        m, "f82_tint" + suffix, A3{kF0, kTint, kCos}, [](T f0, T tint, T c) { return fr::f82_tint(f0, tint, c); },
        "f82_tint(f0, tint, cos_i): the F82-tint form for conductors (Hoffman 2019; Kutz et al. 2021).");
}

py::object python_values(const py::handle& v);

// ---- the registry's dispatch ------------------------------------------------------------------

/// F for a model of the registry ("exact", "schlick:0.8", "f82-tint", "constant:0.3", ...) on a
/// surface given by ior, f0, ior and k, or a named material: glance fresnel's table as an array
/// (cos_i's shape; a named conductor adds a last axis of 3, R G B).
py::array_t<double> registry_reflectance(const std::string& model, const py::object& cos_i, const py::object& ior,
                                         const py::object& f0, const py::object& k,
                                         std::optional<std::string> material) {
    glance::FresnelRequest request; // glance fresnel's own options and rules (fresnel_surface)
    request.model = model;
    const auto number = [](const char* key, const py::object& value) -> std::optional<double> {
        if (value.is_none()) return std::nullopt;
        const py::object v = python_values(value);
        if (py::isinstance<py::bool_>(v) || !(py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)))
            throw py::value_error(std::string(key) + ": a number is needed, not " +
                                  py::str(py::type::of(v).attr("__name__")).cast<std::string>());
        return v.cast<double>();
    };
    request.ior = number("ior", ior);
    request.f0 = number("f0", f0);
    request.k = number("k", k);
    request.material = material;
    glance::FresnelSurface s;
    try {
        s = glance::fresnel_surface(request);
    } catch (const glance::Error& e) {
        throw py::value_error(registry_message(e));
    }
    const Operand<double> c = operand<double>(cos_i, "cos_i");
    check_operand(c, kCos);
    std::vector<py::ssize_t> shape = c.shape;
    if (s.channels == 3) shape.push_back(3);
    py::array_t<double> out(shape);
    double* o = out.mutable_data();
    const std::size_t m = std::size_t(s.channels);
    for_each<1>(c.shape, {strided(c, c.shape.size())}, [&](std::size_t j, const std::array<const char*, 1>& at) {
        const double v = load<double>(at[0]);
        for (std::size_t i = 0; i < m; ++i)
            o[j * m + i] = glance::reflectance(s.choice.model, s.param[i], s.channel[i], v);
    });
    return out;
}

// ---- Environment ----------------------------------------------------------------------------

glance::EnvRange parse_range(const std::string& range) {
    if (range == "hdr") return glance::EnvRange::Hdr;
    if (range == "ldr") return glance::EnvRange::Ldr;
    throw py::value_error("range: '" + glance::printable(range) + "' is not hdr or ldr");
}

py::array_t<float> vec3(glm::vec3 v) {
    py::array_t<float> a(3);
    auto r = a.mutable_unchecked<1>();
    for (int c = 0; c < 3; ++c) r(c) = v[c];
    return a;
}

py::dict light_of(const glance::Environment& env) {
    const glance::EnvLight& l = env.light();
    return py::dict("direction"_a = vec3(l.direction), "irradiance"_a = vec3(l.irradiance),
                    "colour"_a = vec3(l.colour()), "intensity"_a = l.intensity(), "solid_angle_sr"_a = l.solid_angle);
}

/// The fields of `glance info MAP --json`.
py::dict info_of(const glance::Environment& env) {
    const glance::EnvStats& s = env.stats();
    return py::dict("file"_a = text(env.name()), "width"_a = env.image().width, "height"_a = env.image().height,
                    "min_luminance"_a = s.min_luminance, "max_luminance"_a = s.max_luminance,
                    "dynamic_range_stops"_a = s.dynamic_range_stops, "sky_level"_a = s.sky_level,
                    "brightest_direction"_a = vec3(env.light().direction), "light"_a = light_of(env),
                    "replaced_texels"_a = s.replaced_texels);
}

/// An image as an H x W x C float32 array; with premultiplied, an RGBA image's colour is
/// weighted by its alpha (the module's convention, the EXR's), where the library's is straight.
py::array_t<float> image_array(const glance::Image& img, bool premultiplied = false) {
    py::array_t<float> a({img.height, img.width, img.channels});
    float* o = a.mutable_data();
    std::copy(img.pixels.begin(), img.pixels.end(), o);
    if (premultiplied && img.channels == 4)
        for (std::size_t i = 0; i < img.pixels.size(); i += 4)
            for (std::size_t c = 0; c < 3; ++c) o[i + c] = img.pixels[i + c] * img.pixels[i + 3]; // as the EXR writer
    return a;
}

py::array_t<float> lookup(const glance::Environment& env, const py::object& directions) {
    const Operand<float> d = operand<float>(directions, "directions");
    if (d.shape.size() != 2 || d.shape[1] != 3)
        throw py::value_error("directions: an N x 3 array is needed, not one of shape " + shape_text(d.shape));
    const py::ssize_t n = d.shape[0];
    py::array_t<float> out({n, py::ssize_t(3)});
    float* o = out.mutable_data();
    const Strided s = strided(d, 2);
    for (py::ssize_t i = 0; i < n; ++i) {
        const char* row = s.data + i * s.step[0];
        const glm::vec3 v(load<float>(row), load<float>(row + s.step[1]), load<float>(row + 2 * s.step[1]));
        const float len = glm::length(v);
        if (!(len > 0.0f) || !std::isfinite(len))
            throw py::value_error("directions: row " + std::to_string(i) + " is not a finite, non-zero vector");
        const glm::vec3 r = env.radiance(v / len);
        for (int c = 0; c < 3; ++c) o[3 * i + c] = r[c];
        if ((i & 0xffff) == 0xffff && PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
    return out;
}

// ---- a model's materials, textures and cameras: the fields of `glance info MODEL --json` ------

py::object optional_float(const std::optional<float>& v) {
    return v ? py::object(py::float_(*v)) : py::object(py::none());
}

py::list materials_of(const glance::Scene& scene) {
    py::list out;
    for (const glance::SurfaceMaterial& m : scene.materials)
        out.append(py::dict("name"_a = text(m.name), "format"_a = m.gltf ? "gltf" : "obj",
                            "base_colour"_a = vec3(m.base_colour), "opacity"_a = m.opacity,
                            "alpha_cutoff"_a = optional_float(m.alpha_cutoff),
                            "specular"_a = m.specular ? py::object(vec3(*m.specular)) : py::object(py::none()),
                            "shininess"_a = optional_float(m.shininess), "metallic"_a = m.metallic,
                            "roughness"_a = m.roughness, "ior"_a = optional_float(m.ior),
                            "texture"_a = m.base_colour_texture >= 0 ? py::object(py::int_(m.base_colour_texture))
                                                                     : py::object(py::none())));
    return out;
}

py::list textures_of(const glance::Scene& scene) {
    py::list out;
    for (const glance::SurfaceTexture& t : scene.textures)
        out.append(py::dict("name"_a = text(t.name), "width"_a = t.width, "height"_a = t.height,
                            "wrap_s"_a = glance::wrap_name(t.wrap_s), "wrap_t"_a = glance::wrap_name(t.wrap_t),
                            "filter"_a = t.nearest ? "nearest" : "linear"));
    return out;
}

py::list cameras_of(const glance::Scene& scene) {
    py::list out;
    for (const glance::SceneCamera& c : scene.cameras)
        out.append(py::dict("name"_a = text(c.name), "position"_a = vec3(c.camera.position),
                            "look_at"_a = vec3(c.camera.look_at), "up"_a = vec3(c.camera.up),
                            "yfov_deg"_a = c.camera.fov_deg, "aspect"_a = optional_float(c.aspect)));
    return out;
}

// ---- render ---------------------------------------------------------------------------------

/// A numpy array or scalar (np.float32(1.5), np.array([64, 48]), np.bool_) as the Python values it
/// holds, so that an option or a layer list may be given as one; anything else as it is.
py::object python_values(const py::handle& v) {
    const py::module_ np = py::module_::import("numpy");
    if (py::isinstance(v, np.attr("ndarray")) || py::isinstance(v, np.attr("generic"))) return v.attr("tolist")();
    return py::reinterpret_borrow<py::object>(v);
}

/// One keyword argument as the options table's value of its type: a number, numbers (a tuple, a
/// list, an array), a str (which the table reads as the program reads its text), a bool for a
/// flag. Anything else is a ValueError naming the keyword.
glance::OptionValue option_value(const glance::OptionInfo& option, const py::handle& value) {
    using glance::OptionType;
    const py::object v = python_values(value);
    const std::string name(option.key);
    const auto is_number = [](const py::handle& h) {
        return !py::isinstance<py::bool_>(h) && (py::isinstance<py::int_>(h) || py::isinstance<py::float_>(h));
    };
    if (option.type == OptionType::Flag) {
        if (!py::isinstance<py::bool_>(v)) throw py::value_error(name + ": True or False");
        return v.cast<bool>();
    }
    if (py::isinstance<py::bool_>(v)) throw py::value_error(name + ": a flag is given as True or False only to shadows");
    if (py::isinstance<py::str>(v)) return v.cast<std::string>();
    if (is_number(v)) {
        if (option.type == OptionType::Text && option.key == "camera" && py::isinstance<py::int_>(v))
            return py::str(v).cast<std::string>(); // camera=INDEX
        return v.cast<double>();                    // 2**70 becomes 1.2e21, which the range refuses
    }
    if (py::isinstance<py::sequence>(v)) {
        std::vector<double> numbers;
        for (const py::handle item : v.cast<py::sequence>()) {
            if (!is_number(item)) throw py::value_error(name + ": every item must be a number");
            numbers.push_back(item.cast<double>());
        }
        return numbers;
    }
    throw py::value_error(name + ": " + py::str(py::type::of(v).attr("__name__")).cast<std::string>() + " is not a value for it");
}

/// The keywords render() takes, from the table: "size, spp, ...".
std::string python_keywords() {
    std::string out;
    for (const glance::OptionInfo& o : glance::render_options())
        if (o.fronts & glance::front::python) out += (out.empty() ? "" : ", ") + std::string(o.key);
    return out;
}

/// A table default as Python writes it: (800, 800), (0, 1, 0), 'schlick', 1.5, False.
std::string python_default(const glance::OptionInfo& o) {
    using glance::OptionType;
    const std::string d(o.default_text);
    if (o.type == OptionType::Flag) return "False";
    if (d.empty()) return "unset";
    if (o.type == OptionType::Size || o.type == OptionType::Vec3) {
        std::string out = "(";
        for (const char c : d) out += (c == 'x' || c == ',') ? std::string(", ") : std::string(1, c);
        return out + ")";
    }
    if (o.type == OptionType::Text) return "'" + d + "'";
    return d;
}

/// The words of a table, joined for a docstring: "fresnel, fresnel_s, fresnel_p".
template <class Rows, class Word> std::string joined(const Rows& rows, Word word) {
    std::string out;
    for (const auto& row : rows) out += (out.empty() ? "" : ", ") + std::string(word(row));
    return out;
}

std::string render_doc();
/// The docstring, made once and kept for the life of the module.
const std::string& render_doc_text() {
    static const std::string doc = render_doc();
    return doc;
}

/// render()'s docstring: the keyword arguments from the options table, each with its default,
/// unit and help as the program's --help gives them.
std::string render_doc() {
    std::string doc =
        "render(scene, env, **options) -> float32 H x W x 3 (x 4 with background='transparent') array of linear "
        "radiance; with alpha, premultiplied (colour weighted by coverage, as the EXR and render_layers' layers).\n\n"
        "Options, as `glance render`'s with snake_case names, the same defaults and checks (glance/options/options.h); a str "
        "for any of them is read as the program reads its text:\n";
    for (const glance::OptionInfo& o : glance::render_options()) {
        if (!(o.fronts & glance::front::python)) continue;
        std::string help = glance::spell_help(o.help, [](std::string_view key) { return std::string(key) + "="; });
        if (const std::size_t nl = help.find('\n'); nl != std::string::npos) help = help.substr(0, nl); // blend's model list
        doc += "  " + std::string(o.key) + "=" + python_default(o) + (o.unit.empty() ? "" : " (" + std::string(o.unit) + ")") +
               ": " + help + "\n";
    }
    return doc + "The model, the map's range and rotation, and the exposure and tone map belong to Scene.load, "
                 "Environment.load and write_image.\nThe GIL is released while rendering; Ctrl-C raises KeyboardInterrupt.";
}

/// render()'s keyword arguments as a job: the table's defaults for Python, each keyword set
/// through the table, then the checks between them.
glance::RenderJob render_job(const py::kwargs& options) {
    glance::RenderJob job = glance::default_job(glance::front::python);
    for (const auto& [k, value] : options) {
        const std::string key = k.cast<std::string>();
        const glance::OptionInfo* option = glance::option(key, glance::front::python);
        if (!option)
            throw py::type_error("render() got an unexpected keyword argument '" + glance::printable(key) +
                                 "' (options: " + python_keywords() + ")");
        const glance::OptionValue v = option_value(*option, value);
        try {
            glance::set_option(job, *option, v);
        } catch (const glance::Error& e) {
            throw py::value_error(python_message(e));
        }
    }
    try {
        glance::complete_job(job);
    } catch (const glance::Error& e) {
        throw py::value_error(python_message(e));
    }
    return job;
}

/// render() and render_layers(): the job's settings validated and its camera placed, the render
/// on its own thread (Ctrl-C cancels), a glance::Error as ValueError.
glance::RenderedLayers run_render(const glance::Scene& scene, const glance::Environment& env, const glance::RenderJob& job) {
    std::unique_ptr<glance::ValidSettings> settings;
    std::string warning;
    try {
        settings = std::make_unique<glance::ValidSettings>(job.settings);
        warning = glance::place_camera(*settings, job, scene);
    } catch (const glance::Error& e) {
        throw py::value_error(python_message(e));
    }
    // What the program prints as a warning (a file camera skipped) is a Python warning.
    if (!warning.empty() && PyErr_WarnEx(PyExc_UserWarning, one_line(warning).c_str(), 1) != 0)
        throw py::error_already_set();
    std::atomic<bool> cancel{false};
    settings->set_cancel(&cancel);
    glance::RenderedLayers out;
    std::exception_ptr failure;
    {
        // The render on its own thread, this one waiting without the GIL and taking it back every
        // 50 ms to let Python see a signal: Ctrl-C (in a terminal, or Jupyter's interrupt) cancels.
        // A render, unlike a load, can be cancelled, so the worker is joined.
        py::gil_scoped_release release;
        std::atomic<bool> done{false};
        std::thread worker([&] {
            try {
                if (job.backend == glance::Backend::Gl) {
                    out.beauty = glance::render_gl(scene, env, *settings); // headless EGL (glance/gl/gl.h)
                } else {
                    const glance::SceneAccel accel(scene, job.settings.runtime.threads);
                    out = glance::render_layers(accel, env, *settings);
                }
            } catch (...) {
                failure = std::current_exception();
            }
            done = true;
        });
        while (!done) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            py::gil_scoped_acquire acquire;
            if (PyErr_CheckSignals() != 0) {
                cancel = true;
                worker.join();
                throw py::error_already_set();
            }
        }
        worker.join();
    }
    if (failure) {
        try {
            std::rethrow_exception(failure);
        } catch (const glance::Error& e) {
            throw py::value_error(python_message(e));
        }
    }
    return out;
}

py::array_t<float> render(const glance::Scene& scene, const glance::Environment& env, const py::kwargs& options) {
    return image_array(run_render(scene, env, render_job(options)).beauty, true);
}

/// The beauty and the named layers of `glance render --aov` (docs/AOV.md), as arrays by name.
py::dict render_layers(const glance::Scene& scene, const glance::Environment& env, const py::object& layer_names,
                       const py::kwargs& options) {
    glance::RenderJob job = render_job(options);
    const py::object layers = python_values(layer_names);
    std::vector<std::string> names;
    if (py::isinstance<py::str>(layers)) {
        names = glance::split_list(layers.cast<std::string>());
    } else if (py::isinstance<py::sequence>(layers)) {
        for (const py::handle item : layers.cast<py::sequence>()) {
            if (!py::isinstance<py::str>(item)) throw py::value_error("layers: every item must be a layer's name");
            names.push_back(item.cast<std::string>());
        }
    } else {
        throw py::value_error("layers: a layer's name or a sequence of them");
    }
    if (job.backend == glance::Backend::Gl)
        throw py::value_error("layers: the gl backend renders the beauty only; use backend='cpu'");
    try {
        glance::set_option(job, *glance::option("aov", glance::front::render), names); // --aov's rules
    } catch (const glance::Error& e) {
        throw py::value_error("layers: " + one_line(e.problem()));
    }
    const std::vector<glance::Layer>& order = job.settings.film.layers;
    const glance::RenderedLayers out = run_render(scene, env, job);
    py::dict result;
    result["beauty"] = image_array(out.beauty, true);
    for (std::size_t i = 0; i < out.layers.size(); ++i)
        result[py::str(std::string(glance::layer_info(order[i]).name))] = image_array(out.layers[i]);
    return result;
}

// ---- write_image ------------------------------------------------------------------------------

/// The straight colour whose premultiplication by a (in float, as image_array and the EXR writer
/// compute it) gives p back: p / a, or the float next to it that does (one or two steps away for
/// a p that was made so), so that render() then write_image() writes the bytes `glance render`
/// writes. Where a is not above 0 there is nothing to divide by: p is kept as it is.
float straight(float p, float a) {
    if (!(a > 0.0f) || !std::isfinite(a) || !std::isfinite(p)) return p;
    const float s = float(double(p) / double(a));
    if (s * a == p) return s;
    float up = s, down = s;
    for (int i = 0; i < 2; ++i) {
        up = std::nextafter(up, INFINITY);
        down = std::nextafter(down, -INFINITY);
        if (up * a == p) return up;
        if (down * a == p) return down;
    }
    return s;
}

/// An H x W x 3 or x 4 array (premultiplied) as the library's Image (straight), read where it
/// lies; its size within what glance reads back (ImageLimits), checked before anything is made.
glance::Image image_of(const py::object& image) {
    const Operand<float> a = operand<float>(image, "image");
    if (a.shape.size() != 3 || (a.shape[2] != 3 && a.shape[2] != 4))
        throw py::value_error("image: an H x W x 3 or H x W x 4 array is needed, not one of shape " +
                              shape_text(a.shape));
    if (const std::string problem = glance::image_size_problem(a.shape[1], a.shape[0]); !problem.empty())
        throw py::value_error("image: " + problem);
    glance::Image img(int(a.shape[1]), int(a.shape[0]), int(a.shape[2]));
    float* px = img.pixels.data();
    for_each<1>(a.shape, {strided(a, 3)},
                [px](std::size_t j, const std::array<const char*, 1>& at) { px[j] = load<float>(at[0]); });
    if (img.channels == 4)
        for (std::size_t i = 0; i < img.pixels.size(); i += 4)
            for (std::size_t c = 0; c < 3; ++c) px[i + c] = straight(px[i + c], px[i + 3]);
    return img;
}

void write_image(const py::object& path_object, const py::object& image, float exposure, const std::string& tonemap,
                 const std::string& comment) {
    const std::string path = path_arg(path_object, "path");
    check_not_an_input(path); // before the format: writing onto a model's .mtl is refused as such
    glance::WriteOptions o;
    if (!(exposure >= glance::kMinExposure && exposure <= glance::kMaxExposure))
        throw py::value_error("exposure: " + py::str(py::float_(exposure)).cast<std::string>() +
                              " is outside [-64, 64] stops");
    o.exposure = exposure;
    o.comment = comment;
    try {
        o.tone_map = glance::parse_tone_map(tonemap);
    } catch (const glance::Error& e) {
        throw py::value_error(one_line(e.what()));
    }
    const glance::Image img = image_of(image);
    py::gil_scoped_release release;
    reading(
        [&] {
            glance::write_image(path, img, o);
            return 0;
        },
        path);
}

} // namespace

PYBIND11_MODULE(_glance, m) {
    m.doc() = "glance: Fresnel-modulated environment reflections (after Olano 2010), from Python.";
    m.attr("__version__") = glance::version();
    py::register_exception<FileError>(m, "_FileError", PyExc_OSError);
    // A glance::Error that no step above turned into ValueError or OSError still reaches Python
    // as one printable line, never as a RuntimeError carrying a file's control characters.
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const glance::Error& e) {
            PyErr_SetString(PyExc_ValueError, one_line(e.what()).c_str());
        }
    });
    m.def("_wait_for_loads", &wait_for_loads, "At exit: waits for the loads a Ctrl-C left running.");

    py::module_ fresnel = m.def_submodule(
        "fresnel", "Every Fresnel form of glance/fresnel/fresnel.h on numpy arrays; arguments outside the registry's ranges "
                   "(cos_i [-1, 1], eta [0.001, 1000], k [0, 1000], f0 [0, 0.996008], f90 and tint [0, 1], NaN "
                   "outside every range) raise ValueError naming the argument and the range.");
    def_forms<double>(fresnel, "");
    def_forms<float>(fresnel, "_f32"); // glance.fresnel picks these when every array given is float32

    static const std::string reflectance_doc =
        "reflectance(model, cos_i, *, ior=None, f0=None, k=None, material=None): F by a model of the registry (" +
        joined(glance::fresnel_models(), [](const glance::ModelInfo& i) { return i.syntax(); }) +
        "), as `glance fresnel --model` computes it, on a dielectric (ior, default 1.5, or f0), a conductor (ior and "
        "k) or a named material (a conductor adds a last axis: R, G, B). cos_i in [-1, 1] and the rest in `glance "
        "fresnel`'s ranges, else ValueError.";
    fresnel.def("reflectance", &registry_reflectance, "model"_a, "cos_i"_a, py::kw_only(), "ior"_a = py::none(),
                "f0"_a = py::none(), "k"_a = py::none(), "material"_a = py::none(), reflectance_doc.c_str());
    py::list materials;
    for (const glance::OpticalMaterial& mat : glance::optical_materials())
        materials.append(py::dict("name"_a = std::string(mat.name), "conductor"_a = mat.conductor, "ior"_a = mat.ior,
                                  "eta"_a = vec3(mat.eta), "k"_a = vec3(mat.k), "source"_a = std::string(mat.source)));
    fresnel.attr("_materials") = materials;

    py::class_<glance::Environment>(m, "Environment",
                                    "An environment map with its light and ambient SH (glance/env/env.h).")
        .def_static(
            "load",
            [](const py::object& path_obj, const std::string& range, float rotate) {
                const std::string path = path_arg(path_obj, "path");
                const glance::EnvRange r = parse_range(range);
                check_regular_file(path);
                glance::Environment env = reading(
                    [&] {
                        return load_on_worker<glance::Environment>(
                            [path, r, rotate] { return glance::load_environment(path, r, rotate); });
                    },
                    path);
                remember_inputs({path});
                return env;
            },
            "path"_a, "range"_a = "hdr", "rotate"_a = 0.0f,
            "Loads a map (.hdr .exr .pfm .png .jpg; a regular file: FIFOs, devices, folders and '-' are refused) or "
            "'default' (the built-in sky); range 'ldr' is the note's 8-bit version; rotate turns it about +Y in "
            "degrees. Ctrl-C raises KeyboardInterrupt at once.")
        .def_property_readonly(
            "light", &light_of,
            "The light at the map's brightest point: direction, irradiance, colour, intensity, solid_angle_sr.")
        .def_property_readonly(
            "sh",
            [](const glance::Environment& e) {
                py::array_t<float> a({9, 3});
                for (int k = 0; k < 9; ++k)
                    for (int c = 0; c < 3; ++c) a.mutable_at(k, c) = e.ambient_sh().coeffs[k][c];
                return a;
            },
            "The ambient irradiance's 9 SH coefficients (9 x 3, RGB), map space, without the light's region.")
        .def_property_readonly(
            "image", [](const glance::Environment& e) { return image_array(e.image()); },
            "The map as a float32 H x W x 3 array of linear radiance.")
        .def("lookup", &lookup, "directions"_a,
             "Radiance (N x 3) toward each of N world directions (N x 3, any array; normalised first), as a mirror "
             "sees it.")
        .def("info", &info_of, "The fields of `glance info MAP --json`.")
        .def("__repr__", [](const glance::Environment& e) {
            return "<glance.Environment '" + glance::printable(e.name()) + "' " + std::to_string(e.image().width) +
                   "x" + std::to_string(e.image().height) + ">";
        });

    static const std::string scene_load_doc =
        "Loads .obj, .gltf, .glb (a regular file: FIFOs, devices, folders and '-' are refused), or a built-in "
        "model: '" + glance::builtin_model_names("', '") + "'. Ctrl-C raises KeyboardInterrupt at once.";
    py::class_<glance::Scene>(m, "Scene", "Triangle meshes and spheres (glance/scene/scene.h).")
        .def_static(
            "load",
            [](const py::object& path_obj) {
                const std::string path = path_arg(path_obj, "path");
                check_regular_file(path);
                glance::Scene scene = reading(
                    [&] { return load_on_worker<glance::Scene>([path] { return glance::load_scene(path); }); }, path);
                remember_inputs({path});
                remember_inputs(scene.files); // its .mtl, textures, glTF buffers and images
                return scene;
            },
            "path"_a, scene_load_doc.c_str())
        .def_property_readonly("triangles", &glance::Scene::triangle_count, "How many triangles.")
        .def_property_readonly(
            "spheres", [](const glance::Scene& s) { return s.spheres.size(); }, "How many spheres.")
        .def_property_readonly("materials", &materials_of,
                               "The file's materials as it states them (dicts with the fields of `glance info MODEL "
                               "--json`: name, format, base_colour, opacity, alpha_cutoff, specular, shininess, "
                               "metallic, roughness, ior, texture); docs/MATERIALS.md maps them onto the two layers.")
        .def_property_readonly("textures", &textures_of,
                               "The textures the materials use: name, width, height, wrap_s, wrap_t, filter.")
        .def_property_readonly("cameras", &cameras_of,
                               "The file's perspective cameras: name, position, look_at, up, yfov_deg, aspect "
                               "(render(camera=NAME or INDEX) takes one).")
        .def("__repr__", [](const glance::Scene& s) {
            return "<glance.Scene " + std::to_string(s.triangle_count()) + " triangles, " +
                   std::to_string(s.spheres.size()) + " spheres>";
        });

    m.def(
        "render", &render, "scene"_a, "env"_a, render_doc_text().c_str());
    m.def(
        "_render_options",
        [] {
            py::list rows;
            static constexpr const char* kTypes[] = {"flag", "int", "number", "vec3", "size", "text", "list"};
            for (const glance::OptionInfo& o : glance::render_options())
                if (o.fronts & glance::front::python)
                    rows.append(py::dict("key"_a = std::string(o.key), "type"_a = kTypes[int(o.type)],
                                         "default"_a = python_default(o), "unit"_a = std::string(o.unit), "min"_a = o.min,
                                         "max"_a = o.max, "choices"_a = std::vector<std::string>(o.choices.begin(), o.choices.end())));
            return rows;
        },
        "The options table's rows render() takes (glance/options/options.h): key, type, default, unit, range, choices.");
    static const std::string render_layers_doc =
        "render_layers(scene, env, layers, **options) -> dict of float32 H x W x C arrays: 'beauty' (as render() "
        "returns it, premultiplied) and each layer named in layers (a name or a sequence of them, as `glance render "
        "--aov`: " + joined(glance::layer_table(), [](const glance::LayerInfo& l) { return l.name; }) +
        "; docs/AOV.md), C its channels; mirror + blinn_phong is the beauty's colour with "
        "background='transparent'. Options as render()'s; the cpu backend only.";
    m.def("render_layers", &render_layers, "scene"_a, "env"_a, "layers"_a, render_layers_doc.c_str());
    m.def(
        "_tone_maps",
        [] {
            std::vector<std::string> names;
            for (const glance::ToneMapInfo& t : glance::tone_maps()) names.emplace_back(t.name);
            return names;
        },
        "The tone maps' names (glance/image/image.h's tone_maps()): what write_image's tonemap takes.");
    m.def("write_image", &write_image, "path"_a, "image"_a, "exposure"_a = 0.0f, "tonemap"_a = "aces", "comment"_a = "",
          "Writes an H x W x 3 (or x 4, premultiplied as render() returns it) array of linear radiance as .png (tone "
          "mapped, sRGB, straight alpha), .exr (premultiplied), .hdr or .pfm, atomically, as `glance render` writes "
          "its output; comment is stored as the PNG's Comment and the EXR's comments (glance render stores its "
          "command line). A path that is the same file as one a Scene or Environment of this process was loaded "
          "from (the model, its .mtl, textures, buffers and images, the map) is refused.");
}
