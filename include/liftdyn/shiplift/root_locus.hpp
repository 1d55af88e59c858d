#pragma once
/// \file root_locus.hpp
/// Root locus in the distance of the lifting points a: the 14 eigenvalues of A(a) (paper 1, Eq. 14)
/// as a runs over a range, joined into continuous branches, and the branches that cross Re = 0 with
/// the crossing located.

#include <complex>
#include <vector>

#include "liftdyn/field_table.hpp"
#include "liftdyn/numerics/root_finding.hpp"
#include "liftdyn/shiplift/lift_parameters.hpp"
#include "liftdyn/shiplift/model.hpp"
#include "liftdyn/shiplift/types.hpp"

namespace liftdyn {

struct RootLocusOptions {
  double from = 0.0;  ///< First a [m], finite and > 0.
  double to = 0.0;    ///< Last a [m], > from.
  int steps = 0;      ///< Values of a, >= 2, equally spaced, both ends included.
  ModelVariant variant = ModelVariant::kEq12;
  int threads = 0;  ///< For the eigen decompositions; 0 = all cores. The result does not depend on it.
};

/// A branch whose real part changes sign between two steps, located by Brent's method.
struct RootLocusCrossing {
  int branch = 0;     ///< Index into RootLocus::branches columns, 0..13.
  int step = 0;       ///< The crossing lies in [a[step], a[step + 1]].
  double a = 0.0;     ///< Distance of the lifting points where Re(lambda) = 0 on the branch [m].
  int direction = 0;  ///< -1: Re goes from > 0 to < 0 as a grows (the mode becomes stable); +1: the reverse.
  std::complex<double> eigenvalue;  ///< The branch's eigenvalue at the crossing [1/s] (Im = 0: divergence).
  /// Degree of freedom that dominates the crossing mode (modal_table() of stability.hpp at c.a).
  Dof dominant_dof = Dof::kPhi1;
  numerics::RootSearchResult refinement;  ///< Brent's search on Re(lambda(a)) of the branch.
};

/// The columns of `root-locus`'s crossings table: branch, a [m], direction ("destabilising" for +1,
/// "stabilising" for -1), re, im [1/s], dominant_dof, brent_evaluations.
template <>
const FieldTable<RootLocusCrossing>& field_table<RootLocusCrossing>();

struct RootLocus {
  std::vector<double> a;                     ///< [m], steps values.
  std::vector<ComplexStateVector> branches;  ///< branches[k](j): branch j at a[k] [1/s].
  std::vector<RootLocusCrossing> crossings;  ///< In order of step, then branch.
};

/// One point of the locus: branch `branch` at a[k].
struct RootLocusPoint {
  double a = 0.0;                   ///< [m]
  int branch = 0;                   ///< 0..13.
  std::complex<double> eigenvalue;  ///< [1/s]
  bool crosses = false;             ///< The branch crosses Re = 0 somewhere in the range.
};

/// Every point of the locus, a-major (the 14 branches at a[0], then at a[1], ...).
std::vector<RootLocusPoint> root_locus_points(const RootLocus& locus);

/// The columns of `root-locus`'s points table: a [m], branch, re, im [1/s], crosses.
template <>
const FieldTable<RootLocusPoint>& field_table<RootLocusPoint>();

/// Eigenvalues at every a (parallel), joined into branches step by step by the assignment of least
/// total distance (Hungarian method) between each step's eigenvalues and the branches' linear
/// extrapolation from the two previous steps; branch j starts as the j-th eigenvalue at a[0] in the
/// order of eigenvalues(). Each sign change of Re on a branch is refined by Brent on the real part of
/// the eigenvalue of A(a) nearest the branch's linear interpolation, to relative 1e-12 in a. A branch
/// counts as on the axis inside the band |Re| <= kMarginalRelativeTolerance * max(1, |lambda|) of
/// spectral_verdict(): one that only enters or leaves it (the undamped model's neutral modes) does
/// not cross.
/// Throws std::invalid_argument for an empty or inverted range, a <= 0, steps < 2 or invalid parameters.
RootLocus root_locus(const LiftParameters& p, const RootLocusOptions& options);

}  // namespace liftdyn
