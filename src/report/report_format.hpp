#pragma once
// Internal: number formats of the reproduction report. Each returns the text of one number as the
// report prints it; the digits are chosen by the section that prints it.

#include <optional>
#include <string>

namespace liftdyn::report::detail {

/// Fixed-point with `decimals` digits after the point: fixed(18.2431, 3) = "18.243".
std::string fixed(double value, int decimals);
/// Scientific with `decimals` digits after the point and a bare exponent: sci(2.911e10, 3) = "2.911e10",
/// sci(5.8e-3, 1) = "5.8e-3".
std::string sci(double value, int decimals);
/// Signed scientific for small deviations: signed_sci(1.23e-5, 1) = "+1.2e-05".
std::string signed_sci(double value, int decimals);
/// A relative deviation (engine - reference) / reference as a signed percentage: "-2.60 %".
std::string percent(double engine, double reference, int decimals);
/// A fraction as a signed percentage: signed_percent(-0.026, 2) = "-2.60 %".
std::string signed_percent(double fraction, int decimals);
/// fixed(), or "-" when there is no value.
std::string fixed_or_dash(const std::optional<double>& value, int decimals);

}  // namespace liftdyn::report::detail
