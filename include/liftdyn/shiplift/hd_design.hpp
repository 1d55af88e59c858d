#pragma once
/// \file hd_design.hpp
/// Paper 1, Sec. 3.4: the critical distance of the lifting points as a function of the lifting height
/// H and the rope diameter d, a = function(H, d) (Eq. 33), and its minimum over a box of designs.
/// K follows from Eq. (32), K = E pi (d/2)^2 N / H, and the hoist radius from D = 2 R = 66 d; every
/// other parameter is the lift's. The paper minimises Eq. (18) "by the Lagrange multiplier method";
/// here DIRECT-L and a BOBYQA polish do it (box_search.hpp), and the Lagrange (KKT) multipliers of
/// the active bounds are reported from the gradient at the optimum.

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "liftdyn/enum_names.hpp"
#include "liftdyn/field_table.hpp"
#include "liftdyn/numerics/box_search.hpp"
#include "liftdyn/shiplift/lift_parameters.hpp"
#include "liftdyn/shiplift/model.hpp"

namespace liftdyn {

/// The box of designs, paper 1 Sec. 3.4: 120 m < H < 200 m, 32 mm < d < 80 mm.
struct HdBox {
  double H_min = 120.0;  ///< Lifting height [m], > 0.
  double H_max = 200.0;  ///< [m], > H_min.
  double d_min = 0.032;  ///< Rope diameter [m], > 0.
  double d_max = 0.080;  ///< [m], > d_min.
};

/// Paper 1, Sec. 3.4: number of chamber ropes N [-] and rope modulus E [Pa] of Eq. (32), and the hoist
/// diameter per rope diameter D / d = 2 R / d [-].
inline constexpr double kPaperRopeCount = 48.0;
inline constexpr double kPaperRopeModulus = 4.91e10;
inline constexpr double kPaperHoistDiameterRatio = 66.0;

/// Rope data and search settings of the (H, d) design.
struct HdDesignOptions {
  HdBox box;
  double N = kPaperRopeCount;                              ///< Number of chamber ropes [-].
  double E = kPaperRopeModulus;                            ///< Rope elastic modulus [Pa].
  double hoist_diameter_ratio = kPaperHoistDiameterRatio;  ///< D / d = 2 R / d [-].
  numerics::BoxSearchOptions search{300, 300, 1e-10};
  ModelVariant variant = ModelVariant::kEq12;  ///< For the static criterion.
};

/// Which critical distance is minimised.
enum class HdCriterion {
  kEq18,    ///< Eq. (18) as printed (paper 1's choice).
  kStatic,  ///< The engine's exact criterion: the root of det S(a) = 0 (a_cr_static()).
};

/// The lift with H [m] and d [m] set, K from Eq. (32) with options.N and options.E, and
/// R = options.hoist_diameter_ratio * d / 2. Throws std::invalid_argument when H or d is not > 0.
LiftParameters hd_lift(const LiftParameters& base, double H, double d, const HdDesignOptions& options = {});

/// Checks a box of designs as optimize_hd() does: bounds finite, > 0 and not inverted (std::invalid_argument
/// naming H or d), the base lift valid, and Eq. (23) real over the box (K R^2 < (1 + t1) C at H_min, d_max).
void check_hd_box(const LiftParameters& base, const HdDesignOptions& options);

/// a(H, d) [m] by the criterion (Eq. 33); empty where it has no value (Eq. 18 with a negative radicand,
/// det S without a positive root). The static criterion uses a_cr_static_closed_form().
std::optional<double> hd_critical_distance(const LiftParameters& base, double H, double d,
                                           HdCriterion criterion, const HdDesignOptions& options = {});

/// First-order optimality of one design variable at the optimum of a box-constrained problem:
/// grad a = mu_lower - mu_upper with mu >= 0 and mu = 0 on an inactive bound (KKT).
struct HdVariableKkt {
  bool at_lower = false;    ///< Within kHdActiveTolerance of the lower bound.
  bool at_upper = false;    ///< Within kHdActiveTolerance of the upper bound.
  double derivative = 0.0;  ///< Partial derivative of a at the optimum [m/m], by finite differences.
  double multiplier = 0.0;  ///< Multiplier of the active bound [m/m] (>= 0 at a KKT point); 0 when free.
};

/// A bound counts as active when the optimum lies within this fraction of the box width of it: ten
/// times the polish's x_tolerance of 1e-10, so a polish that stops one tolerance short still counts.
inline constexpr double kHdActiveTolerance = 1e-9;
/// Finite-difference step for the gradient, as a fraction of the box width: central differences
/// then err by about (1e-6)^2 relatively through truncation and eps / 1e-6 = 2e-10 through rounding.
inline constexpr double kHdGradientStep = 1e-6;

/// The minimum of a(H, d) over the box for one criterion.
struct HdOptimum {
  HdCriterion criterion = HdCriterion::kEq18;
  double H = 0.0;                    ///< [m]
  double d = 0.0;                    ///< [m]
  double a_min = 0.0;                ///< a(H, d) at the optimum [m].
  double K = 0.0;                    ///< Eq. (32) at the optimum [N/m].
  double R = 0.0;                    ///< hoist_diameter_ratio d / 2 [m] (33 d with the paper's ratio).
  std::array<HdVariableKkt, 2> kkt;  ///< [0]: H, [1]: d.
  numerics::SearchSummary summary;
};

/// The entries of the box (`optimize-hd`'s `box`): H_min, H_max, d_min, d_max [m].
template <>
const FieldTable<HdBox>& field_table<HdBox>();
/// The rope constants of the design (`optimize-hd`'s `rope` group; the box has its own table):
/// rope.N [-], rope.E [Pa], rope.hoist_diameter_ratio [-].
template <>
const FieldTable<HdDesignOptions>& field_table<HdDesignOptions>();
/// The entries of one variable's KKT data (`optimize-hd`): active ("lower", "upper" or "none"),
/// derivative [-: m/m], multiplier [-: m/m].
template <>
const FieldTable<HdVariableKkt>& field_table<HdVariableKkt>();
/// The scalar entries of an optimum (`optimize-hd`; its active bounds and KKT data are a list and a
/// group): criterion, H, d, a_min [m], K [N/m], R [m], status, evaluations. A failed search has no
/// optimum: its K and R are nothing.
template <>
const FieldTable<HdOptimum>& field_table<HdOptimum>();

/// Both optima and the check of the static one against the bracketing search a_cr_static().
struct HdDesign {
  HdOptimum eq18;
  HdOptimum exact;
  /// a_cr_static() at the exact optimum [m]; NaN when the exact search failed or a_cr_static finds none.
  double a_cr_static_check = std::numeric_limits<double>::quiet_NaN();
};

/// Minimises a(H, d) over options.box for Eq. (18) and for the static criterion. Throws
/// std::invalid_argument for an empty, inverted or non-positive box, invalid base parameters, or a box
/// where Eq. (23) has no real value (K R^2 >= (1 + t1) C, checked at H_min, d_max where K R^2, which
/// grows as d^4 / H, is largest).
HdDesign optimize_hd(const LiftParameters& base, const HdDesignOptions& options = {});

/// Both criteria on an nH x nd grid spanning the box (corners included), row-major in H:
/// value index = iH * nd + id. Parallel over H rows; the result does not depend on `threads`.
struct HdGrid {
  std::vector<double> H, d;                  ///< [m]
  std::vector<std::optional<double>> eq18;   ///< [m]
  std::vector<std::optional<double>> exact;  ///< [m]
};
HdGrid evaluate_hd_grid(const LiftParameters& base, int nH, int nd, const HdDesignOptions& options = {},
                        int threads = 0);

}  // namespace liftdyn

namespace liftdyn {

/// Names of HdCriterion (enum_names.hpp).
template <>
struct EnumNames<HdCriterion> {
  static constexpr const char* kWhat = "criterion";
  static constexpr std::array kEntries{std::pair{HdCriterion::kEq18, "eq18"},
                                       std::pair{HdCriterion::kStatic, "static"}};
};

}  // namespace liftdyn
