#pragma once
// Internal: the arithmetic of SUNDIALS' serial N_Vector, compiled with liftdyn's flags. Debian's
// libsundials 6.4.1 is built without optimisation (every local variable lives on the stack: about 23
// instructions per element of N_VLinearSum, against 5 here), and CVODE on the 14 states of the lift
// spent about half of every step in those kernels (docs/benchmarks.md).

#include <nvector/nvector_serial.h>

namespace liftdyn::detail {

/// Replaces the arithmetic of the serial vector `v` (made by N_VNew_Serial) by liftdyn's loops and
/// adds the fused operations (linear combination, scale-add-multi and the vector-array forms) that
/// the serial vector leaves off. Every result is bitwise the one of SUNDIALS' kernels: the same
/// operations in the same order, the fused ones as SUNDIALS' fall-back loops compute them. Vectors
/// cloned from `v` (every work vector of CVODE) inherit the operations.
void use_compiled_serial_ops(N_Vector v);

}  // namespace liftdyn::detail
