// Error metrics of a run curve y_run(x) against reference points (x_i, y_i).
// The run curve is sorted by x and interpolated linearly onto each reference x_i that lies
// inside its range (reference points outside it are counted as n_outside and not used; so
// are, as n_gap, those next to a run row whose y is not a number, where the curve has a gap
// that is not interpolated across, and, as n_ref_nan, reference rows that are not numbers):
//   e_i = y_run(x_i) - y_i
//   rmse = sqrt(mean e_i^2), max_abs = max |e_i|,
//   mean_rel = mean |e_i| / |y_i|, max_rel = max |e_i| / |y_i|   (over y_i != 0),
// all in the units of y (relative errors dimensionless). The peak of each curve is its largest
// y and the x where it occurs (for a time series: the time of the peak).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace sedisph::post {

struct Metrics {
    std::size_t n = 0, n_outside = 0, n_rel = 0;
    std::size_t n_gap = 0;     ///< reference points where the run curve has no number (nan rows)
    std::size_t n_ref_nan = 0; ///< reference rows whose x or y is not a number
    double rmse = 0, max_abs = 0, mean_rel = 0, max_rel = 0;
    double run_peak_x = 0, run_peak_y = 0, ref_peak_x = 0, ref_peak_y = 0;
};

/// The names of the metrics above, as compare --metric and expect.toml's error spell them.
inline constexpr std::array<const char*, 4> metric_names{"rmse", "max_abs", "mean_rel", "max_rel"};

/// "rmse, max_abs, mean_rel, max_rel" (for messages).
inline std::string metric_names_list() {
    std::string s;
    for (const char* n : metric_names)
        s += (s.empty() ? "" : ", ") + std::string(n);
    return s;
}

/// The metric of m called name, one of metric_names (std::invalid_argument for another name:
/// the command line and expect.toml are checked before).
double metric_value(const Metrics& m, const std::string& name);

/// Linear interpolation of (xs, ys) (xs sorted ascending) at x; NaN outside [xs.front, xs.back].
double interpolate_linear(const std::vector<double>& xs, const std::vector<double>& ys, double x);

/// Metrics as above. Non-finite run values are dropped before interpolation.
Metrics compare_curves(std::vector<double> run_x, std::vector<double> run_y,
                       const std::vector<double>& ref_x, const std::vector<double>& ref_y);

} // namespace sedisph::post
