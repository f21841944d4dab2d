#include "lines.hpp"

#include <vtkCellArray.h>
#include <vtkContourFilter.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStripper.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sedisph::post {

std::vector<Polyline> iso_lines(const Grid& g, const std::vector<double>& values, double iso) {
    vtkNew<vtkImageData> img;
    img->SetDimensions(g.nx, g.ny, 1);
    img->SetOrigin(g.x0, g.y0, 0);
    img->SetSpacing(g.d, g.d, 1);
    vtkNew<vtkDoubleArray> a;
    a->SetName("f");
    a->SetNumberOfValues(static_cast<vtkIdType>(g.size()));
    for (std::size_t k = 0; k < g.size(); ++k)
        a->SetValue(static_cast<vtkIdType>(k), values[k]);
    img->GetPointData()->SetScalars(a);

    vtkNew<vtkContourFilter> contour;
    contour->SetInputData(img);
    contour->SetValue(0, iso);
    vtkNew<vtkStripper> strip;
    strip->SetInputConnection(contour->GetOutputPort());
    strip->JoinContiguousSegmentsOn();
    strip->SetMaximumLength(100000000);
    strip->Update();
    vtkPolyData* out = strip->GetOutput();

    std::vector<Polyline> lines;
    vtkCellArray* cells = out->GetLines();
    vtkNew<vtkIdList> ids;
    cells->InitTraversal();
    while (cells->GetNextCell(ids)) {
        Polyline l;
        for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
            double p[3];
            out->GetPoint(ids->GetId(k), p);
            l.push_back({p[0], p[1]});
        }
        if (l.size() >= 2)
            lines.push_back(std::move(l));
    }
    return lines;
}

std::vector<Polyline> keep_where(const std::vector<Polyline>& lines,
                                 const std::function<bool(double, double)>& keep) {
    std::vector<Polyline> out;
    for (const auto& l : lines) {
        Polyline piece;
        for (const auto& p : l) {
            if (keep(p[0], p[1])) {
                piece.push_back(p);
                continue;
            }
            if (piece.size() >= 2)
                out.push_back(piece);
            piece.clear();
        }
        if (piece.size() >= 2)
            out.push_back(piece);
    }
    return out;
}

double length(const Polyline& l) {
    double s = 0;
    for (std::size_t k = 1; k < l.size(); ++k)
        s += std::hypot(l[k][0] - l[k - 1][0], l[k][1] - l[k - 1][1]);
    return s;
}

void orient_and_sort(std::vector<Polyline>& lines) {
    for (auto& l : lines)
        if (l.back() < l.front())
            std::reverse(l.begin(), l.end());
    std::stable_sort(lines.begin(), lines.end(),
                     [](const Polyline& a, const Polyline& b) { return length(a) > length(b); });
}

namespace {
/// The (merged) wet run that starts at the first wet sample at or after `from`: its last wet
/// sample, and the sum of f over its wet samples. {n, 0} if there is none.
std::pair<std::size_t, double> wet_run(const std::vector<double>& s, const std::vector<double>& f,
                                       double iso, double max_gap, std::size_t& from) {
    const std::size_t n = s.size();
    std::size_t k = from;
    while (k < n && !(f[k] >= iso))
        ++k;
    if (k == n) {
        from = n;
        return {n, 0.0};
    }
    std::size_t last_wet = k;
    double sum = 0;
    for (; k < n; ++k) {
        if (f[k] >= iso) {
            last_wet = k;
            sum += f[k];
            continue;
        }
        if (s[k] - s[last_wet] > max_gap)
            break;
    }
    from = k;
    return {last_wet, sum};
}

/// Where f falls through iso after the wet sample last_wet (linear interpolation).
double wet_end(const std::vector<double>& s, const std::vector<double>& f, double iso,
               std::size_t last_wet) {
    if (last_wet + 1 >= s.size())
        return s[last_wet];
    const double f0 = f[last_wet], f1 = f[last_wet + 1];
    const double t = f0 == f1 ? 0.0 : (f0 - iso) / (f0 - f1);
    return s[last_wet] + std::clamp(t, 0.0, 1.0) * (s[last_wet + 1] - s[last_wet]);
}
} // namespace

double first_wet_end(const std::vector<double>& s, const std::vector<double>& f, double iso,
                     double max_gap) {
    std::size_t from = 0;
    const auto [last_wet, sum] = wet_run(s, f, iso, max_gap, from);
    return last_wet == s.size() ? std::numeric_limits<double>::quiet_NaN()
                                : wet_end(s, f, iso, last_wet);
}

double main_wet_end(const std::vector<double>& s, const std::vector<double>& f, double iso,
                    double max_gap) {
    std::size_t from = 0, best = s.size();
    double best_sum = 0;
    while (from < s.size()) {
        const auto [last_wet, sum] = wet_run(s, f, iso, max_gap, from);
        if (last_wet != s.size() && sum > best_sum) {
            best = last_wet;
            best_sum = sum;
        }
    }
    return best == s.size() ? std::numeric_limits<double>::quiet_NaN() : wet_end(s, f, iso, best);
}

} // namespace sedisph::post
