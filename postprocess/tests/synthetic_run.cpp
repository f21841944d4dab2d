#include "synthetic_run.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkTypeUInt32Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>
#include <vtkZLibDataCompressor.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace synth {

namespace fs = std::filesystem;

std::vector<P> lattice(double dx, int nx, int ny, const std::function<bool(double, double)>& inside,
                       std::uint8_t phase,
                       const std::function<std::array<double, 3>(double, double)>& uvp) {
    std::vector<P> out;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            P q;
            q.x = (i + 0.5) * dx;
            q.y = (j + 0.5) * dx;
            if (!inside(q.x, q.y))
                continue;
            q.m = q.rho * dx * dx;
            q.phase = phase;
            if (uvp) {
                const auto v = uvp(q.x, q.y);
                q.vx = v[0];
                q.vy = v[1];
                q.p = v[2];
            }
            out.push_back(q);
        }
    return out;
}

std::vector<P> tank_walls(double dx, double x1, double y1) {
    std::vector<P> out;
    auto add = [&](double x, double y) {
        P q;
        q.x = x;
        q.y = y;
        q.m = q.rho * dx * dx;
        q.kind = 1;
        out.push_back(q);
    };
    for (int k = 0; k < 3; ++k) {
        for (double x = -2.5 * dx; x < x1; x += dx)
            add(x, -(k + 0.5) * dx);
        for (double y = 0.5 * dx; y < y1; y += dx)
            add(-(k + 0.5) * dx, y);
    }
    return out;
}

void write(const fs::path& dir, const Run& run) {
    fs::remove_all(dir);
    fs::create_directories(dir / "frames");
    std::string pvd = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
                      "byte_order=\"LittleEndian\">\n  <Collection>\n";
    for (std::size_t f = 0; f < run.frames.size(); ++f) {
        const auto& ps = run.frames[f].particles;
        const auto n = static_cast<vtkIdType>(ps.size());
        vtkNew<vtkUnstructuredGrid> g;
        vtkNew<vtkPoints> pts;
        pts->SetDataTypeToDouble();
        vtkNew<vtkDoubleArray> vel, p, rho, m;
        vtkNew<vtkUnsignedCharArray> phase, kind;
        vtkNew<vtkTypeUInt32Array> id;
        vel->SetName("velocity");
        vel->SetNumberOfComponents(3);
        p->SetName("pressure");
        rho->SetName("density");
        m->SetName("mass");
        phase->SetName("phase");
        kind->SetName("kind");
        id->SetName("id");
        vtkNew<vtkIdTypeArray> offsets, conn;
        for (vtkIdType i = 0; i < n; ++i) {
            const P& q = ps[static_cast<std::size_t>(i)];
            pts->InsertNextPoint(q.x, q.y, 0);
            vel->InsertNextTuple3(q.vx, q.vy, 0);
            p->InsertNextValue(q.p);
            rho->InsertNextValue(q.rho);
            m->InsertNextValue(q.m);
            phase->InsertNextValue(q.phase);
            kind->InsertNextValue(q.kind);
            id->InsertNextValue(static_cast<std::uint32_t>(i));
            offsets->InsertNextValue(i);
            conn->InsertNextValue(i);
        }
        offsets->InsertNextValue(n);
        g->SetPoints(pts);
        vtkNew<vtkCellArray> cells;
        cells->SetData(offsets, conn);
        g->SetCells(VTK_VERTEX, cells);
        vtkPointData* pd = g->GetPointData();
        pd->AddArray(vel);
        pd->AddArray(p);
        pd->AddArray(rho);
        if (run.write_mass)
            pd->AddArray(m);
        if (run.write_phase)
            pd->AddArray(phase);
        pd->AddArray(kind);
        pd->AddArray(id);
        vtkFieldData* fd = g->GetFieldData();
        auto number = [&](const char* name, double v) {
            vtkNew<vtkDoubleArray> a;
            a->SetName(name);
            a->InsertNextValue(v);
            fd->AddArray(a);
        };
        number("TimeValue", run.frames[f].time);
        number("dx", run.dx);
        number("h", run.h);
        vtkNew<vtkStringArray> kernel, names;
        kernel->SetName("kernel");
        kernel->InsertNextValue(run.kernel);
        names->SetName("phase_names");
        vtkNew<vtkDoubleArray> rho0;
        rho0->SetName("phase_rho0");
        for (std::size_t k = 0; k < run.phases.size(); ++k) {
            names->InsertNextValue(run.phases[k]);
            rho0->InsertNextValue(run.rho0[k]);
        }
        fd->AddArray(kernel);
        fd->AddArray(names);
        fd->AddArray(rho0);

        char name[64];
        std::snprintf(name, sizeof name, "frames/particles_%06zu.vtu", f);
        vtkNew<vtkXMLUnstructuredGridWriter> w;
        w->SetFileName((dir / name).c_str());
        w->SetInputData(g);
        w->SetDataModeToAppended();
        w->EncodeAppendedDataOff();
        w->SetHeaderTypeToUInt64();
        vtkNew<vtkZLibDataCompressor> z;
        w->SetCompressor(z);
        if (w->Write() != 1)
            throw std::runtime_error("cannot write synthetic frame");
        pvd += "    <DataSet timestep=\"" + std::to_string(run.frames[f].time) +
               "\" group=\"\" part=\"0\" file=\"" + name + "\"/>\n";
    }
    pvd += "  </Collection>\n</VTKFile>\n";
    std::ofstream(dir / "run.pvd") << pvd;
}

} // namespace synth
