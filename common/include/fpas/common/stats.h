#pragma once
// Summary statistics for metrics and benchmarks.

#include <vector>

namespace fpas {

/// Median of the values (mean of the middle two for an even count); 0 for an empty input.
double Median(std::vector<double> values);
/// Arithmetic mean; 0 for an empty input.
double Mean(const std::vector<double>& values);
/// Sample standard deviation (n - 1 in the denominator): the spread over seeds; 0 for fewer than two values.
double SampleStandardDeviation(const std::vector<double>& values);
/// Root mean square; 0 for an empty input.
double Rms(const std::vector<double>& values);
/// Largest absolute value; 0 for an empty input.
double MaxAbs(const std::vector<double>& values);

}  // namespace fpas
