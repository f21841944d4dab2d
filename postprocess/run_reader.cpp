#include "run_reader.hpp"

#include "number_format.hpp"
#include "vtu_check.hpp"

#include <vtkCallbackCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <new>
#include <sstream>

namespace sedisph::post {

namespace fs = std::filesystem;

namespace {
bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

// At most 200 characters of s, for a message.
std::string clip(const std::string& s) {
    return s.size() <= 200 ? s : s.substr(0, 200) + "...";
}

// The value of name="..." in one element's text (a space before the name). By hand, not
// std::regex: libstdc++'s regex recurses once per character matched and overflowed the
// stack on a 30 kB attribute (tests/fuzz_regressions/post/).
std::string attribute(const std::string& element, const std::string& name) {
    for (std::size_t at = element.find(name); at != std::string::npos;
         at = element.find(name, at + 1)) {
        if (at == 0 || !is_space(element[at - 1]))
            continue;
        std::size_t i = at + name.size();
        while (i < element.size() && is_space(element[i]))
            ++i;
        if (i >= element.size() || element[i] != '=')
            continue;
        ++i;
        while (i < element.size() && is_space(element[i]))
            ++i;
        if (i >= element.size() || element[i] != '"')
            continue;
        const std::size_t end = element.find('"', i + 1);
        if (end == std::string::npos)
            continue;
        return element.substr(i + 1, end - i - 1);
    }
    return {};
}

// Collects VTK error and warning messages of one reader instead of printing them.
struct Messages {
    std::string text;
    static void callback(vtkObject*, unsigned long, void* self, void* data) {
        auto* me = static_cast<Messages*>(self);
        if (data && me->text.size() < 2000) {
            std::string msg = static_cast<const char*>(data);
            // Keep the message, not the "ERROR: In file, line" preamble.
            const auto nl = msg.find('\n');
            if (nl != std::string::npos)
                msg = msg.substr(nl + 1);
            while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' '))
                msg.pop_back();
            me->text += (me->text.empty() ? "" : "; ") + msg;
        }
    }
};
} // namespace

Run open_run(const fs::path& dir) {
    std::error_code ec; // a path too long or unreadable is then "missing", not an exception
    if (!fs::exists(dir, ec))
        throw PostError(dir.string() + ": no such run folder");
    const fs::path pvd = fs::is_directory(dir, ec) ? dir / "run.pvd" : dir;
    if (!fs::exists(pvd, ec))
        throw PostError(pvd.string() + ": missing; " + dir.string() +
                        " does not look like a SediSPH run folder");
    std::ifstream in(pvd);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    if (text.find("<VTKFile") == std::string::npos ||
        text.find("type=\"Collection\"") == std::string::npos)
        throw PostError(pvd.string() + ": not a ParaView collection (.pvd) file");

    Run run;
    run.dir = pvd.parent_path();
    // Every <DataSet ...> element (the name followed by a space, '/' or '>').
    const std::string tag = "<DataSet";
    for (std::size_t at = text.find(tag); at != std::string::npos; at = text.find(tag, at + 1)) {
        const std::size_t after = at + tag.size();
        if (after < text.size() && !is_space(text[after]) && text[after] != '/' &&
            text[after] != '>')
            continue;
        const std::size_t close = text.find('>', after);
        if (close == std::string::npos)
            throw PostError(pvd.string() + ": a DataSet entry is not closed (truncated?)");
        const std::string el = text.substr(at, close - at + 1);
        const std::string t = attribute(el, "timestep"), f = attribute(el, "file");
        if (f.empty())
            throw PostError(pvd.string() +
                            ": a DataSet entry without a file attribute: " + clip(el));
        FrameRef ref;
        char* end = nullptr;
        ref.time = std::strtod(t.c_str(), &end);
        if (t.empty() || *end != '\0' || !std::isfinite(ref.time))
            throw PostError(pvd.string() + ": DataSet entry with a bad timestep \"" + clip(t) +
                            "\"");
        ref.file = run.dir / f;
        if (!fs::exists(ref.file, ec))
            throw PostError(pvd.string() + ": lists frame " + clip(f) + " but " +
                            clip(ref.file.string()) +
                            " does not exist (incomplete or moved run folder?)");
        run.frames.push_back(ref);
    }
    if (run.frames.empty())
        throw PostError(pvd.string() + ": lists no frames");
    return run;
}

std::size_t nearest_frame(const Run& run, double t) {
    if (run.frames.empty())
        throw PostError(run.dir.string() + ": the run has no frames");
    std::vector<double> times;
    for (const auto& f : run.frames)
        times.push_back(f.time);
    std::sort(times.begin(), times.end());
    double gap = 0;
    for (std::size_t i = 1; i < times.size(); ++i)
        gap = std::max(gap, times[i] - times[i - 1]);
    const double first = times.front(), last = times.back();
    // Half the largest interval, and a rounding allowance (pvd times are printed decimals).
    const double slack = gap / 2 + 1e-9 * std::max({1.0, std::abs(first), std::abs(last)});
    const std::string range = "the run's frames are at t = " + fmt(first) + " to " + fmt(last) +
                              " s (" + std::to_string(run.frames.size()) + " frames)";
    if (!std::isfinite(t))
        throw PostError("run " + run.dir.string() + ": requested t = " + fmt(t) +
                        " s is not a finite time; " + range);
    if (t < first - slack || t > last + slack)
        throw PostError("run " + run.dir.string() + ": requested t = " + fmt(t) +
                        " s is outside the run; " + range + ", and a time may lie at most " +
                        fmt(gap / 2) + " s (half the largest frame interval) beyond either end");
    std::size_t best = 0;
    for (std::size_t i = 1; i < run.frames.size(); ++i)
        if (std::abs(run.frames[i].time - t) < std::abs(run.frames[best].time - t))
            best = i;
    return best;
}

double Frame::volume(std::size_t i) const {
    if (has_mass && has_density && rho[i] > 0)
        return m[i] / rho[i];
    return dx * dx;
}

int Frame::phase_index(const std::string& name) const {
    for (std::size_t k = 0; k < phase_names.size(); ++k)
        if (phase_names[k] == name)
            return static_cast<int>(k);
    std::string known;
    for (const auto& n : phase_names)
        known += (known.empty() ? "" : ", ") + n;
    throw PostError(file.string() + ": no phase called \"" + name + "\" (phases: " + known + ")");
}

Frame read_frame(const fs::path& file) {
    const std::string where = file.string() + ": ";
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
        throw PostError(where + "missing frame file");
    std::string text;
    {
        std::ifstream in(file, std::ios::binary);
        if (!in.is_open())
            throw PostError(where + "cannot open the frame file");
        std::stringstream ss;
        ss << in.rdbuf();
        text = ss.str();
    }
    if (text.substr(0, 512).find("<VTKFile") == std::string::npos)
        throw PostError(where + "not a VTK XML file");
    if (text.substr(0, 512).find("type=\"UnstructuredGrid\"") == std::string::npos)
        throw PostError(where + "a VTK file but not an UnstructuredGrid (.vtu) frame");
    // VTK 9.1's reader crashes on some malformed files (fuzzing): it reads only the text
    // that vtu_check.hpp accepts, from memory, so the file cannot change in between.
    check_vtu(text, file.string());

    Messages msgs;
    vtkNew<vtkCallbackCommand> cb;
    cb->SetCallback(&Messages::callback);
    cb->SetClientData(&msgs);
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->AddObserver(vtkCommand::ErrorEvent, cb);
    reader->AddObserver(vtkCommand::WarningEvent, cb);
    reader->ReadFromInputStringOn();
    reader->SetInputString(text);
    text = std::string(); // VTK holds its own copy
    try {
        reader->Update();
    } catch (const std::bad_alloc&) {
        // A corrupt block header can ask VTK for an impossible buffer (found by fuzzing).
        throw PostError(where + "cannot read the frame (corrupt: a data block claims more "
                                "memory than there is)");
    }
    if (!msgs.text.empty())
        throw PostError(where + "cannot read the frame (truncated or corrupt?): " + msgs.text);
    vtkUnstructuredGrid* g = reader->GetOutput();
    if (!g || !g->GetPoints())
        throw PostError(where + "the frame holds no points (truncated or corrupt?)");

    Frame f;
    f.file = file;
    const auto n = static_cast<std::size_t>(g->GetNumberOfPoints());
    f.x.resize(n);
    f.y.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        double p[3];
        g->GetPoint(static_cast<vtkIdType>(i), p);
        f.x[i] = p[0];
        f.y[i] = p[1];
    }

    vtkFieldData* fd = g->GetFieldData();
    auto number = [&](const char* name, bool required) {
        vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
        if (!a || a->GetNumberOfTuples() < 1) {
            if (required)
                throw PostError(where + "field data " + name +
                                " is missing (not a SediSPH frame?)");
            return std::numeric_limits<double>::quiet_NaN();
        }
        return a->GetComponent(0, 0);
    };
    f.time = number("TimeValue", true);
    f.dx = number("dx", true);
    f.h = number("h", true);
    if (!(f.dx > 0) || !(f.h > 0))
        throw PostError(where + "dx and h must be positive");
    auto strings = [&](const char* name) {
        std::vector<std::string> v;
        auto* a = fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray(name)) : nullptr;
        if (!a)
            throw PostError(where + "field data " + name + " is missing (not a SediSPH frame?)");
        for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
            v.push_back(a->GetValue(i));
        return v;
    };
    const auto kernel = strings("kernel");
    if (kernel.size() != 1)
        throw PostError(where + "field data kernel must hold one name");
    f.kernel = kernel[0];
    f.phase_names = strings("phase_names");
    if (vtkDataArray* a = fd->GetArray("phase_rho0"))
        for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
            f.phase_rho0.push_back(a->GetComponent(i, 0));

    vtkPointData* pd = g->GetPointData();
    auto array = [&](const char* name, int comps) -> vtkDataArray* {
        vtkDataArray* a = pd->GetArray(name);
        if (!a)
            return nullptr;
        if (a->GetNumberOfComponents() != comps ||
            static_cast<std::size_t>(a->GetNumberOfTuples()) != n)
            throw PostError(where + "point array " + name + " has " +
                            std::to_string(a->GetNumberOfTuples()) + " tuples of " +
                            std::to_string(a->GetNumberOfComponents()) + " components, expected " +
                            std::to_string(n) + " of " + std::to_string(comps));
        return a;
    };
    auto scalars = [&](const char* name, std::vector<double>& out) {
        vtkDataArray* a = array(name, 1);
        if (!a)
            return false;
        out.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            out[i] = a->GetComponent(static_cast<vtkIdType>(i), 0);
        return true;
    };
    if (vtkDataArray* v = array("velocity", 3)) {
        f.has_velocity = true;
        f.vx.resize(n);
        f.vy.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            f.vx[i] = v->GetComponent(static_cast<vtkIdType>(i), 0);
            f.vy[i] = v->GetComponent(static_cast<vtkIdType>(i), 1);
        }
    }
    f.has_pressure = scalars("pressure", f.p);
    f.has_density = scalars("density", f.rho);
    f.has_mass = scalars("mass", f.m);
    auto bytes = [&](const char* name, std::vector<std::uint8_t>& out, double max) {
        std::vector<double> v;
        if (!scalars(name, v))
            return false;
        out.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            if (!(v[i] >= 0 && v[i] <= max))
                throw PostError(where + "point array " + name + " holds " + std::to_string(v[i]) +
                                " at particle " + std::to_string(i) + ", expected 0.." +
                                std::to_string(static_cast<int>(max)));
            out[i] = static_cast<std::uint8_t>(v[i]);
        }
        return true;
    };
    f.has_kind = bytes("kind", f.kind, 1);
    // A frame without kind reads as all fluid, which is right only if it holds no wall
    // particles: the solver says how many it wrote (frames of other writers do not).
    const double walls = number("wall_particles", false);
    if (!f.has_kind && walls > 0)
        throw PostError(where + "the frame holds " + std::to_string(static_cast<long>(walls)) +
                        " wall particles but no kind array, so they cannot be told from the "
                        "fluid; run the scene again with \"kind\" in output.fields");
    if (!f.phase_names.empty())
        f.has_phase = bytes("phase", f.phase, static_cast<double>(f.phase_names.size() - 1));
    if (!f.has_phase && f.phase_names.size() > 1)
        throw PostError(where + "the phase array is missing but the run has " +
                        std::to_string(f.phase_names.size()) + " phases");
    if (vtkDataArray* a = array("id", 1)) {
        f.has_id = true;
        f.id.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            f.id[i] = static_cast<std::uint32_t>(a->GetComponent(static_cast<vtkIdType>(i), 0));
    }
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(f.x[i]) || !std::isfinite(f.y[i]))
            throw PostError(where + "particle " + std::to_string(i) + " has a non-finite position");
    return f;
}

} // namespace sedisph::post
