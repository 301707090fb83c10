#pragma once
/// @file
/// The Pareto front of accuracy against cost: the points that no other point beats in both.

#include <vector>

namespace jam::analysis {

/// One way of computing an answer: what it cost and how far its answer is from the reference's.
struct CostAndError {
  double cost = 0.0;       ///< core-seconds [s] (any unit, the same for every point)
  double abs_error = 0.0;  ///< |answer − reference answer| (the answer's unit); NaN: unknown
};

/// Marks the points on the Pareto front: a point is on it unless another point costs no more
/// and errs no more, and is better in at least one of the two. A point with a cost or an error
/// that is not finite is on no front and beats no point. The reference belongs in the set with
/// abs_error = 0: nothing errs less, so it is on the front unless another point of error 0
/// costs less, and every point that costs more than it is off the front (it lies on the front
/// only by its cost). Equal points are all on the front.
std::vector<bool> pareto_front(const std::vector<CostAndError>& points);

}  // namespace jam::analysis
