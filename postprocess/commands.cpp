#include "commands.hpp"

#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataWriter.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>

namespace sedisph::post {

namespace fs = std::filesystem;

namespace {
constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();

void progress_line(bool on, std::size_t k, std::size_t n, const fs::path& file) {
    if (on)
        std::cerr << "sedisph-post: frame " << (k + 1) << "/" << n << " " << file.string() << "\r"
                  << (k + 1 == n ? "\n" : "") << std::flush;
}

std::vector<double> range(double a, double b, double step) {
    std::vector<double> v;
    const auto n = static_cast<std::size_t>(std::max(0.0, std::floor((b - a) / step))) + 1;
    v.reserve(n);
    for (std::size_t k = 0; k < n; ++k)
        v.push_back(a + static_cast<double>(k) * step);
    return v;
}

std::string num(double v) {
    return fmt(v);
}
} // namespace

Scaling martin_moyce(double a, double g) {
    Scaling s;
    s.x_scale = a;
    s.t_scale = std::sqrt(a / (2 * g));
    s.description = "Martin & Moyce (1952): T = t sqrt(2 g / a), Z = x_front / a, H = height / "
                    "a, with a = " +
                    num(a) + " m, g = " + num(g) + " m/s^2";
    return s;
}

FrontResult front_of(const Frame& f, const FrontOptions& o) {
    const int k = f.phase_index(o.phase);
    const auto keep = [&](std::size_t i) { return f.is_fluid(i) && f.phase_of(i) == k; };
    FrontResult r;
    r.time = f.time;
    bool any = false;
    for (std::size_t i = 0; i < f.size() && !any; ++i)
        any = keep(i);
    if (!any) {
        r.x_front = r.height = r.x_max = r.y_bed = nan_v;
        return r;
    }
    const auto b = bounds(f, keep, 0);
    const Sampler s(f);
    const double step = f.dx / 10, R = s.support(), gap = o.max_gap_dx * f.dx;
    r.y_bed = o.bed_y ? *o.bed_y : b[1] - f.dx / 2;
    r.x_max = b[2];

    // A band of lines, not one: SPH particles may hover a particle gap or so above a wall
    // (boundary repulsion), so the thin tongue at the front can miss a single line.
    const auto band = range(f.dx / 2, R, f.dx / 4);
    const auto xs = range(b[0] - R, b[2] + R, step);
    std::vector<double> fx(xs.size(), 0.0);
    for (std::size_t i = 0; i < xs.size(); ++i)
        for (double dy : band)
            fx[i] = std::max(fx[i], s.at(xs[i], r.y_bed + dy).fill_phase(k));
    r.x_front = first_wet_end(xs, fx, 0.5, gap);

    const double x_back = o.back_x ? *o.back_x : b[0] - f.dx / 2;
    const auto ys = range(r.y_bed + f.dx / 2, b[3] + R, step);
    std::vector<double> fy(ys.size(), 0.0);
    for (std::size_t i = 0; i < ys.size(); ++i)
        for (double dxb : band)
            fy[i] = std::max(fy[i], s.at(x_back + dxb, ys[i]).fill_phase(k));
    r.height = first_wet_end(ys, fy, 0.5, gap) - r.y_bed;
    return r;
}

Table front_table(const Run& run, const FrontOptions& o, bool progress) {
    Table t;
    t.comments = {
        "sedisph-post front: run " + run.dir.string() + ", phase " + o.phase,
        "method: fill fraction F = c_phase / (1 - c_wall) from plain SPH kernel sums "
        "c = sum V_j W_ij (run's kernel); front = where max F over the bed band y_bed + [dx/2, 2h] "
        "falls through 0.5, height = the same up the band x_back + [dx/2, 2h] "
        "(docs/postprocess.md)",
        "time_s: frame time [s]",
        "x_front_m: front position [m]",
        "height_back_m: height of the phase at the back (smallest-x) wall above y_bed [m]",
        "x_max_particle_m: largest x of a particle of the phase (raw, for comparison) [m]",
        "y_bed_m: bed level used [m]",
    };
    t.names = {"time_s", "x_front_m", "height_back_m", "x_max_particle_m", "y_bed_m"};
    if (o.scaling.active()) {
        t.comments.push_back("T, Z, H: dimensionless time, front and height; " +
                             o.scaling.description);
        for (const char* n : {"T", "Z", "H"})
            t.names.push_back(n);
    }
    for (std::size_t k = 0; k < run.frames.size(); ++k) {
        progress_line(progress, k, run.frames.size(), run.frames[k].file);
        const Frame f = read_frame(run.frames[k].file);
        const FrontResult r = front_of(f, o);
        std::vector<double> row{r.time, r.x_front, r.height, r.x_max, r.y_bed};
        if (o.scaling.active()) {
            row.push_back(r.time / o.scaling.t_scale);
            row.push_back(r.x_front / o.scaling.x_scale);
            row.push_back(r.height / o.scaling.x_scale);
        }
        t.rows.push_back(row);
    }
    return t;
}

std::vector<std::size_t> select_frames(const Run& run, const std::vector<double>& times,
                                       std::vector<std::string>* notes) {
    std::vector<std::size_t> out;
    if (times.empty()) {
        for (std::size_t k = 0; k < run.frames.size(); ++k)
            out.push_back(k);
        return out;
    }
    std::set<std::size_t> seen;
    for (double t : times) {
        const std::size_t k = nearest_frame(run, t);
        if (notes)
            notes->push_back("requested t = " + num(t) + " s -> frame " +
                             run.frames[k].file.filename().string() +
                             " at t = " + num(run.frames[k].time) + " s");
        if (seen.insert(k).second)
            out.push_back(k);
    }
    return out;
}

namespace {
Grid grid_around(const Frame& f, const std::function<bool(std::size_t)>& keep) {
    const double R = 2 * f.h;
    const auto b = bounds(f, keep, R + f.dx);
    return make_grid(b[0], b[1], b[2], b[3], f.dx / 2);
}

Table lines_table(const Run& run, const std::vector<double>& times, bool progress,
                  const std::vector<std::string>& head,
                  const std::function<std::vector<Polyline>(const Frame&)>& extract) {
    Table t;
    t.comments = head;
    std::vector<std::string> notes;
    const auto frames = select_frames(run, times, &notes);
    for (const auto& n : notes)
        t.comments.push_back(n);
    t.comments.push_back("time_s: time of the frame used [s]");
    t.comments.push_back("line: index of the polyline in that frame (0 = longest)");
    t.comments.push_back("x_m, y_m: polyline vertex, in order along the line [m]");
    t.names = {"time_s", "line", "x_m", "y_m"};
    for (std::size_t k = 0; k < frames.size(); ++k) {
        const auto& ref = run.frames[frames[k]];
        progress_line(progress, k, frames.size(), ref.file);
        const Frame f = read_frame(ref.file);
        const auto lines = extract(f);
        for (std::size_t l = 0; l < lines.size(); ++l)
            for (const auto& p : lines[l])
                t.rows.push_back({f.time, static_cast<double>(l), p[0], p[1]});
    }
    return t;
}
} // namespace

bool on_free_surface(const Sampler& s, int phase, double x, double y) {
    const Sample q = s.at(x, y);
    if (q.c_wall >= 0.5)
        return false; // inside a wall
    if (q.fill_fluid() >= 0.75)
        return false; // inside the fluid: an interface with another phase, not a free surface
    if (q.c_wall < 0.01)
        return true; // no wall within reach
    // Near a wall: drop the underside of fluid that hovers over a wall (SPH boundary
    // repulsion leaves a gap of about a particle spacing): there the fluid (grad F) lies on
    // the far side of the wall (grad c_wall), i.e. the two gradients point apart.
    const double e = s.frame().dx / 4;
    const Sample xp = s.at(x + e, y), xm = s.at(x - e, y), yp = s.at(x, y + e), ym = s.at(x, y - e);
    const double fx = xp.fill_phase(phase) - xm.fill_phase(phase);
    const double fy = yp.fill_phase(phase) - ym.fill_phase(phase);
    const double wx = xp.c_wall - xm.c_wall, wy = yp.c_wall - ym.c_wall;
    const double nf = std::hypot(fx, fy), nw = std::hypot(wx, wy);
    if (nf == 0 || nw == 0)
        return true;
    return (fx * wx + fy * wy) / (nf * nw) > -0.5;
}

std::vector<Polyline> surface_of(const Frame& f, int phase) {
    const auto keep = [&](std::size_t i) { return f.is_fluid(i) && f.phase_of(i) == phase; };
    bool any = false;
    for (std::size_t i = 0; i < f.size() && !any; ++i)
        any = keep(i);
    if (!any)
        return {};
    const Sampler s(f);
    const Grid g = grid_around(f, keep);
    const auto samples = sample_grid(s, g);
    std::vector<double> v(samples.size());
    for (std::size_t k = 0; k < v.size(); ++k)
        v[k] = samples[k].fill_phase(phase);
    auto lines = keep_where(iso_lines(g, v, 0.5),
                            [&](double x, double y) { return on_free_surface(s, phase, x, y); });
    orient_and_sort(lines);
    return lines;
}

Table surface_table(const Run& run, const std::string& phase, const std::vector<double>& times,
                    bool progress) {
    const std::vector<std::string> head = {
        "sedisph-post surface: run " + run.dir.string() + ", phase " + phase,
        "method: 0.5 iso-line of the fill fraction F = c_phase / (1 - c_wall), c = plain SPH "
        "kernel sum sum V_j W_ij (not Shepard-normalised), on a grid of spacing dx/2, marching "
        "squares + vtkStripper; removed: points inside walls (c_wall >= 0.5), interfaces with "
        "other phases (F_fluid >= "
        "0.75) and the underside of "
        "fluid hovering over a wall (grad F and grad c_wall more than 120 degrees apart)"};
    return lines_table(run, times, progress, head,
                       [&](const Frame& f) { return surface_of(f, f.phase_index(phase)); });
}

std::vector<Polyline> interface_of(const Frame& f, int a, int b) {
    const auto keep = [&](std::size_t i) {
        return f.is_fluid(i) && (f.phase_of(i) == a || f.phase_of(i) == b);
    };
    bool has_a = false, has_b = false;
    for (std::size_t i = 0; i < f.size(); ++i)
        if (f.is_fluid(i)) {
            has_a = has_a || f.phase_of(i) == a;
            has_b = has_b || f.phase_of(i) == b;
        }
    if (!has_a || !has_b)
        return {};
    const Sampler s(f);
    const Grid g = grid_around(f, keep);
    const auto samples = sample_grid(s, g);
    const auto phi = [&](const Sample& q) {
        const double ca = q.c_phase[static_cast<std::size_t>(a)];
        const double cb = q.c_phase[static_cast<std::size_t>(b)];
        const double room = 1 - q.c_wall;
        if (room < 0.25)
            return 0.0;
        return ca / std::max(ca + cb, 0.5 * room);
    };
    std::vector<double> v(samples.size());
    for (std::size_t k = 0; k < v.size(); ++k)
        v[k] = phi(samples[k]);
    auto lines = keep_where(iso_lines(g, v, 0.5), [&](double x, double y) {
        const Sample q = s.at(x, y);
        const double ca = q.c_phase[static_cast<std::size_t>(a)];
        const double cb = q.c_phase[static_cast<std::size_t>(b)];
        return q.c_wall < 0.5 && q.fill(ca + cb) >= 0.5 && ca > 0 && cb > 0;
    });
    orient_and_sort(lines);
    return lines;
}

Table interface_table(const Run& run, const std::string& a, const std::string& b,
                      const std::vector<double>& times, bool progress) {
    const std::vector<std::string> head = {
        "sedisph-post interface: run " + run.dir.string() + ", between " + a + " and " + b,
        "method: 0.5 iso-line of phi = c_" + a + " / max(c_" + a + " + c_" + b +
            ", (1 - c_wall)/2), c = plain SPH kernel sums sum V_j W_ij, grid spacing dx/2, "
            "kept where both phases fill the kernel (F >= 0.5) and outside walls"};
    return lines_table(run, times, progress, head, [&](const Frame& f) {
        const int ia = f.phase_index(a), ib = f.phase_index(b);
        if (ia == ib)
            throw PostError("interface: the two phases must differ (got " + a + " twice)");
        return interface_of(f, ia, ib);
    });
}

Table probe_table(const Run& run, const std::vector<std::array<double, 2>>& points,
                  const std::vector<std::string>& fields, bool progress) {
    for (const auto& fl : fields)
        if (fl != "pressure" && fl != "velocity" && fl != "density")
            throw PostError("probe: unknown field \"" + fl +
                            "\" (known: pressure, velocity, density)");
    Table t;
    t.comments = {"sedisph-post probe: run " + run.dir.string(),
                  "method: Shepard interpolation f = sum V_j f_j W_ij / sum V_j W_ij over fluid "
                  "particles within 2h (run's kernel); nan where no fluid particle is within 2h",
                  "time_s: frame time [s]"};
    t.names = {"time_s"};
    for (std::size_t i = 0; i < points.size(); ++i) {
        std::string p = "p"; // in steps: GCC 12 warns falsely (-Wrestrict) on "p" + string
        p += std::to_string(i);
        p += "_";
        t.comments.push_back("probe " + std::to_string(i) + " at x = " + num(points[i][0]) +
                             " m, y = " + num(points[i][1]) + " m:");
        t.comments.push_back("  " + p +
                             "kernel_sum: sum of V_j W_ij over fluid (~1 inside the "
                             "fluid, <1 near a surface or wall) [-]");
        t.names.push_back(p + "kernel_sum");
        for (const auto& fl : fields) {
            if (fl == "pressure") {
                t.comments.push_back("  " + p + "pressure [Pa]");
                t.names.push_back(p + "pressure");
            } else if (fl == "velocity") {
                t.comments.push_back("  " + p + "u, " + p + "v: velocity components [m/s]");
                t.names.push_back(p + "u");
                t.names.push_back(p + "v");
            } else {
                t.comments.push_back("  " + p + "density [kg/m^3]");
                t.names.push_back(p + "density");
            }
        }
    }
    for (std::size_t k = 0; k < run.frames.size(); ++k) {
        progress_line(progress, k, run.frames.size(), run.frames[k].file);
        const Frame f = read_frame(run.frames[k].file);
        for (const auto& fl : fields)
            if ((fl == "pressure" && !f.has_pressure) || (fl == "velocity" && !f.has_velocity) ||
                (fl == "density" && !f.has_density))
                throw PostError(f.file.string() + ": probe field " + fl +
                                " was not written in this run");
        const Sampler s(f);
        std::vector<double> row{f.time};
        for (const auto& pt : points) {
            const Sample q = s.at(pt[0], pt[1]);
            row.push_back(q.c_fluid);
            for (const auto& fl : fields) {
                if (fl == "pressure")
                    row.push_back(q.p);
                else if (fl == "velocity") {
                    row.push_back(q.u);
                    row.push_back(q.v);
                } else
                    row.push_back(q.rho);
            }
        }
        t.rows.push_back(row);
    }
    return t;
}

double gauge_of(const Sampler& s, double x) {
    const Frame& f = s.frame();
    const auto all = bounds(
        f, [](std::size_t) { return true; }, 0);
    const auto fluid = bounds(
        f, [&](std::size_t i) { return f.is_fluid(i); }, 0);
    const auto ys = range(all[1], fluid[3] + s.support(), f.dx / 10);
    std::vector<double> v(ys.size());
    for (std::size_t k = 0; k < ys.size(); ++k)
        v[k] = s.at(x, ys[k]).fill_fluid();
    return first_wet_end(ys, v, 0.5, 2 * f.dx);
}

Table gauge_table(const Run& run, const std::vector<double>& xs, bool progress) {
    Table t;
    t.comments = {"sedisph-post probe --gauge: run " + run.dir.string(),
                  "method: up the vertical line x, the free surface is where the fill fraction "
                  "F = c_fluid / (1 - c_wall) (plain SPH kernel sums) falls through 0.5 at the "
                  "top of the first wet stretch above the bed; nan where the line is dry",
                  "time_s: frame time [s]"};
    t.names = {"time_s"};
    for (std::size_t i = 0; i < xs.size(); ++i) {
        std::string name = "g"; // built in steps: GCC 12 warns falsely (-Wrestrict) on "g" + s
        name += std::to_string(i);
        name += "_y_m";
        t.comments.push_back(name + ": free-surface elevation (y) at x = " + num(xs[i]) + " m [m]");
        t.names.push_back(name);
    }
    for (std::size_t k = 0; k < run.frames.size(); ++k) {
        progress_line(progress, k, run.frames.size(), run.frames[k].file);
        const Frame f = read_frame(run.frames[k].file);
        const Sampler s(f);
        std::vector<double> row{f.time};
        for (double x : xs)
            row.push_back(gauge_of(s, x));
        t.rows.push_back(row);
    }
    return t;
}

void write_field(const Run& run, const FieldOptions& o, const fs::path& out) {
    const std::size_t k = nearest_frame(run, o.time);
    const Frame f = read_frame(run.frames[k].file);
    const Sampler s(f);
    std::array<double, 4> box;
    if (o.box)
        box = *o.box;
    else
        box = bounds(
            f, [](std::size_t) { return true; }, 0);
    if (!(o.spacing > 0))
        throw PostError("field: --grid must be a positive spacing in metres");
    const Grid g = make_grid(box[0], box[1], box[2], box[3], o.spacing);
    const auto samples = sample_grid(s, g);
    const std::size_t np = std::max<std::size_t>(f.phase_names.size(), 1);

    vtkNew<vtkImageData> img;
    img->SetDimensions(g.nx, g.ny, 1);
    img->SetOrigin(g.x0, g.y0, 0);
    img->SetSpacing(g.d, g.d, 1);
    const auto n = static_cast<vtkIdType>(g.size());
    auto scalar = [&](const std::string& name) {
        vtkNew<vtkDoubleArray> a;
        a->SetName(name.c_str());
        a->SetNumberOfValues(n);
        img->GetPointData()->AddArray(a);
        return a.GetPointer();
    };
    vtkNew<vtkDoubleArray> vel;
    vel->SetName("velocity");
    vel->SetNumberOfComponents(3);
    vel->SetNumberOfTuples(n);
    img->GetPointData()->AddArray(vel);
    img->GetPointData()->SetActiveVectors("velocity");
    vtkDoubleArray* speed = scalar("speed");
    vtkDoubleArray* p = scalar("pressure");
    vtkDoubleArray* rho = scalar("density");
    vtkDoubleArray* ksum = scalar("kernel_sum");
    vtkDoubleArray* fill = scalar("fluid_fraction");
    std::vector<vtkDoubleArray*> frac;
    for (std::size_t ph = 0; ph < np; ++ph)
        frac.push_back(scalar("fraction_" +
                              (f.phase_names.empty() ? std::string("fluid") : f.phase_names[ph])));

    Table t;
    t.comments = {
        "sedisph-post field: run " + run.dir.string() + ", frame " + f.file.filename().string() +
            " at t = " + num(f.time) + " s (requested " + num(o.time) + " s), grid " +
            std::to_string(g.nx) + " x " + std::to_string(g.ny) + " spacing " + num(g.d) + " m",
        "method: Shepard interpolation over fluid particles (u, v, speed, pressure, density; nan "
        "where no fluid particle is within 2h); plain kernel sums for kernel_sum and fractions",
        "x_m, y_m: grid point [m]; u_m_s, v_m_s: velocity [m/s]; speed_m_s: |V| [m/s]",
        "pressure_Pa [Pa]; density_kg_m3 [kg/m^3]",
        "kernel_sum: sum V_j W_ij over fluid [-]; fluid_fraction: c_fluid / (1 - c_wall) [-]",
        "fraction_<phase>: c_phase / (1 - c_wall), volume fraction of that phase [-]"};
    t.names = {"x_m",         "y_m",           "u_m_s",      "v_m_s",         "speed_m_s",
               "pressure_Pa", "density_kg_m3", "kernel_sum", "fluid_fraction"};
    for (std::size_t ph = 0; ph < np; ++ph)
        t.names.push_back(std::string(frac[ph]->GetName()));
    t.rows.reserve(g.size());
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
            const auto id = g.index(i, j);
            const Sample& q = samples[id];
            const auto vid = static_cast<vtkIdType>(id);
            const double sp = std::hypot(q.u, q.v);
            vel->SetTuple3(vid, q.u, q.v, 0);
            speed->SetValue(vid, sp);
            p->SetValue(vid, q.p);
            rho->SetValue(vid, q.rho);
            ksum->SetValue(vid, q.c_fluid);
            fill->SetValue(vid, q.fill_fluid());
            std::vector<double> row{g.x(i), g.y(j), q.u,       q.v,           sp,
                                    q.p,    q.rho,  q.c_fluid, q.fill_fluid()};
            for (std::size_t ph = 0; ph < np; ++ph) {
                const double fr = q.fill_phase(static_cast<int>(ph));
                frac[ph]->SetValue(vid, fr);
                row.push_back(fr);
            }
            t.rows.push_back(row);
        }

    fs::path csv = out;
    csv.replace_extension(".csv");
    if (csv == out)
        throw PostError(out.string() + ": the field output must end in .vti");
    write_atomically(out, [&](const fs::path& tmp) {
        vtkNew<vtkXMLImageDataWriter> w;
        w->SetFileName(tmp.c_str());
        w->SetInputData(img);
        w->SetDataModeToAppended();
        w->EncodeAppendedDataOff();
        if (w->Write() != 1)
            throw PostError(out.string() + ": cannot write the .vti file");
    });
    write_text_atomically(csv, to_csv(t));
    std::cerr << "sedisph-post field: frame " << f.file.filename().string()
              << " at t = " << num(f.time) << " s -> " << out.string() << " and " << csv.string()
              << "\n";
}

std::string paraview_script(const Run& run) {
    const Frame f = read_frame(run.frames.front().file);
    std::ostringstream o;
    o << "# ParaView script written by `sedisph-post paraview` for the run in this folder.\n"
         "#   paraview --script=view.py             (interactive)\n"
         "#   pvbatch view.py --screenshot out.png [--time T]   (needs a display or offscreen "
         "build)\n"
         "#   pvbatch view.py --check     (no rendering: prints the point counts per layer)\n"
         "# Fluid particles as points coloured by velocity magnitude (one colour map per\n"
         "# phase, so phases are distinguishable), walls (kind == 1) grey.\n"
         "import os\nimport sys\n"
         "from paraview.simple import *\n\n"
         "here = os.path.dirname(os.path.abspath(__file__))\n"
         "phases = [";
    for (std::size_t k = 0; k < f.phase_names.size(); ++k)
        o << (k ? ", " : "") << "'" << f.phase_names[k] << "'";
    o << "]\n"
         "maps = ['Cool to Warm', 'Inferno (matplotlib)', 'Viridis (matplotlib)', 'Jet']\n"
         "dx = "
      << fmt(f.dx)
      << "\n"
         "has_kind = "
      << (f.has_kind ? "True" : "False")
      << "\n"
         "has_phase = "
      << (f.has_phase ? "True" : "False")
      << "\n"
         "has_velocity = "
      << (f.has_velocity ? "True" : "False")
      << "\n"
         R"PY(
run = PVDReader(registrationName='run.pvd', FileName=os.path.join(here, 'run.pvd'))
args = sys.argv[1:]


def select(src, array, value, name):
    t = Threshold(registrationName=name, Input=src)
    t.Scalars = ['POINTS', array]
    t.LowerThreshold = value - 0.5
    t.UpperThreshold = value + 0.5
    return t


walls = select(run, 'kind', 1, 'walls') if has_kind else None
fluid = select(run, 'kind', 0, 'fluid') if has_kind else run
parts = []
if has_phase and len(phases) > 1:
    for k, name in enumerate(phases):
        parts.append((name, select(fluid, 'phase', k, name)))
else:
    parts.append((phases[0] if phases else 'fluid', fluid))

if '--check' in args:  # no rendering (e.g. no display): report what would be shown
    times = run.TimestepValues
    try:
        print('frames', len(times))
    except TypeError:
        print('frames', 1)
    if walls is not None:
        walls.UpdatePipeline()
        print('walls', walls.GetDataInformation().GetNumberOfPoints())
    for name, src in parts:
        src.UpdatePipeline()
        print('phase', name, src.GetDataInformation().GetNumberOfPoints())
    sys.exit(0)

view = GetActiveViewOrCreate('RenderView')
view.InteractionMode = '2D'
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass


def points(src, size):
    d = Show(src, view)
    d.SetRepresentationType('Points')
    d.PointSize = size
    return d


if walls is not None:
    dw = points(walls, 2)
    dw.ColorArrayName = ['POINTS', '']
    dw.AmbientColor = dw.DiffuseColor = [0.55, 0.55, 0.55]

fluid_displays = []
for k, (name, src) in enumerate(parts):
    d = points(src, 4)
    fluid_displays.append(d)
    if has_velocity:
        ColorBy(d, ('POINTS', 'velocity', 'Magnitude'))
        if len(parts) > 1:
            d.UseSeparateColorMap = 1
        lut = d.LookupTable
        lut.ApplyPreset(maps[k % len(maps)], True)
        d.RescaleTransferFunctionToDataRange(False, True)
        d.SetScalarBarVisibility(view, True)
        bar = GetScalarBar(lut, view)
        bar.Title = '|V| [m/s] ' + name
        bar.ComponentTitle = ''
        bar.TitleColor = bar.LabelColor = [0, 0, 0]
        bar.WindowLocation = 'Any Location'
        bar.Position = [0.80, 0.05 + 0.45 * k]
        bar.RangeLabelFormat = '%-#6.2f'
        bar.TitleFontSize = bar.LabelFontSize = 12
        bar.ScalarBarLength = 0.4

scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
if '--time' in args:
    scene.AnimationTime = float(args[args.index('--time') + 1])
else:
    times = run.TimestepValues
    try:
        scene.AnimationTime = times[-1]
    except (TypeError, IndexError):
        pass
# The colour range of the displayed time, not of the first frame (all at rest).
if has_velocity:
    for d in fluid_displays:
        d.RescaleTransferFunctionToDataRange(False, True)
ResetCamera(view)
Render(view)
if '--screenshot' in args:
    SaveScreenshot(args[args.index('--screenshot') + 1], view, ImageResolution=[1600, 800])
)PY";
    return o.str();
}

} // namespace sedisph::post
