#include "metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace sedisph::post {

double metric_value(const Metrics& m, const std::string& name) {
    if (name == "rmse")
        return m.rmse;
    if (name == "max_abs")
        return m.max_abs;
    if (name == "mean_rel")
        return m.mean_rel;
    if (name == "max_rel")
        return m.max_rel;
    throw std::invalid_argument("unknown metric \"" + name + "\" (known: " + metric_names_list() +
                                ")");
}

double interpolate_linear(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (xs.empty() || x < xs.front() || x > xs.back())
        return nan;
    if (xs.size() == 1)
        return ys[0];
    auto it = std::upper_bound(xs.begin(), xs.end(), x);
    std::size_t k = it == xs.end() ? xs.size() - 1 : static_cast<std::size_t>(it - xs.begin());
    k = std::max<std::size_t>(k, 1);
    const double x0 = xs[k - 1], x1 = xs[k];
    if (x1 == x0)
        return ys[k];
    return ys[k - 1] + (x - x0) / (x1 - x0) * (ys[k] - ys[k - 1]);
}

Metrics compare_curves(std::vector<double> run_x, std::vector<double> run_y,
                       const std::vector<double>& ref_x, const std::vector<double>& ref_y) {
    std::vector<std::size_t> order(run_x.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return run_x[a] < run_x[b]; });
    // Rows with a finite x are kept even where y is not a number (a frame without the
    // phase): a reference point between such a row and its neighbour lies in a gap of the
    // run curve and is not bridged by interpolating across it.
    std::vector<double> xs, ys, all_x, all_y;
    for (std::size_t k : order) {
        if (!std::isfinite(run_x[k]))
            continue;
        all_x.push_back(run_x[k]);
        all_y.push_back(run_y[k]);
        if (std::isfinite(run_y[k])) {
            xs.push_back(run_x[k]);
            ys.push_back(run_y[k]);
        }
    }
    const auto in_gap = [&](double x) {
        if (all_x.empty() || x < all_x.front() || x > all_x.back())
            return false;
        auto it = std::lower_bound(all_x.begin(), all_x.end(), x);
        const auto k = static_cast<std::size_t>(it - all_x.begin());
        if (all_x[k] == x)
            return !std::isfinite(all_y[k]);
        return !std::isfinite(all_y[k]) || !std::isfinite(all_y[k - 1]);
    };

    Metrics m;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    m.run_peak_x = m.run_peak_y = m.ref_peak_x = m.ref_peak_y = nan;
    for (std::size_t k = 0; k < xs.size(); ++k)
        if (std::isnan(m.run_peak_y) || ys[k] > m.run_peak_y) {
            m.run_peak_y = ys[k];
            m.run_peak_x = xs[k];
        }
    double se = 0, sr = 0;
    for (std::size_t i = 0; i < ref_x.size(); ++i) {
        if (std::isfinite(ref_y[i]) && (std::isnan(m.ref_peak_y) || ref_y[i] > m.ref_peak_y)) {
            m.ref_peak_y = ref_y[i];
            m.ref_peak_x = ref_x[i];
        }
        if (!std::isfinite(ref_x[i]) || !std::isfinite(ref_y[i])) {
            ++m.n_ref_nan;
            continue;
        }
        if (in_gap(ref_x[i])) {
            ++m.n_gap;
            continue;
        }
        const double yr = interpolate_linear(xs, ys, ref_x[i]);
        if (std::isnan(yr)) {
            ++m.n_outside;
            continue;
        }
        const double e = std::abs(yr - ref_y[i]);
        ++m.n;
        se += e * e;
        m.max_abs = std::max(m.max_abs, e);
        if (ref_y[i] != 0) {
            ++m.n_rel;
            const double rel = e / std::abs(ref_y[i]);
            sr += rel;
            m.max_rel = std::max(m.max_rel, rel);
        }
    }
    if (m.n == 0) {
        m.rmse = m.max_abs = m.mean_rel = m.max_rel = nan;
        return m;
    }
    m.rmse = std::sqrt(se / static_cast<double>(m.n));
    m.mean_rel = m.n_rel ? sr / static_cast<double>(m.n_rel) : nan;
    if (!m.n_rel)
        m.max_rel = nan;
    return m;
}

} // namespace sedisph::post
