// Lines from sampled fields.
//
// iso_lines: the iso-line F = iso of a field sampled on a regular Grid, by marching squares
//   (vtkContourFilter on a 2D vtkImageData, linear interpolation along cell edges, so the line
//   is exact for a field linear in each cell) joined into ordered polylines by vtkStripper.
//   Positions in the grid's units [m].
// first_wet_end: along a sampled line s_0 < s_1 < ... with values f_k, the "wet" runs are the
//   stretches with f >= iso; runs separated by dry gaps no longer than max_gap are merged, and
//   the result is the end s* of the first (merged) run, located by linear interpolation of f
//   between the last wet and the first dry sample. Used for the height at a wall and the
//   wave-gauge elevation (up a vertical line).
// main_wet_end: the same end of the merged run that holds the most of f: the front along the
//   bed, of the main body (not of grains left behind on a slope or a droplet ahead).
#pragma once

#include "interpolate.hpp"

#include <array>
#include <functional>
#include <vector>

namespace sedisph::post {

using Polyline = std::vector<std::array<double, 2>>;

std::vector<Polyline> iso_lines(const Grid& g, const std::vector<double>& values, double iso);

/// Cut the lines where keep(x, y) is false; pieces with fewer than 2 points are dropped.
std::vector<Polyline> keep_where(const std::vector<Polyline>& lines,
                                 const std::function<bool(double, double)>& keep);

/// Orient each line from smaller to larger x (then y) and sort by length, longest first.
void orient_and_sort(std::vector<Polyline>& lines);

double length(const Polyline& l);

/// See above; NaN if no sample is wet.
double first_wet_end(const std::vector<double>& s, const std::vector<double>& f, double iso,
                     double max_gap);

/// The same end, of the (merged) run holding the most of f (sum of f over its wet samples) in
/// place of the first: the front of the main body, not of particles left behind it or of a
/// droplet ahead. NaN if no sample is wet.
double main_wet_end(const std::vector<double>& s, const std::vector<double>& f, double iso,
                    double max_gap);

} // namespace sedisph::post
