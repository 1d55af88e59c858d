#include "internal/sundials_serial_ops.hpp"

#include <algorithm>
#include <cmath>

namespace liftdyn::detail {
namespace {

using Index = sunindextype;

double* data(N_Vector v) { return NV_DATA_S(v); }
Index size(N_Vector v) { return NV_LENGTH_S(v); }

// z = a x + b y with SUNDIALS' special cases that round differently: a (x + y) when a = b and
// a (x - y) when a = -b (N_VLinearSum_Serial; its other cases give the same bits as a x + b y).
void linear_sum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
  const double* xd = data(x);
  const double* yd = data(y);
  double* zd = data(z);
  const Index n = size(x);
  if (a == b) {
    for (Index i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
  } else if (a == -b) {
    for (Index i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
  } else {
    for (Index i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
  }
}

void constant(sunrealtype c, N_Vector z) { std::fill_n(data(z), size(z), c); }

void product(N_Vector x, N_Vector y, N_Vector z) {
  const double* xd = data(x);
  const double* yd = data(y);
  double* zd = data(z);
  for (Index i = 0, n = size(x); i < n; ++i) zd[i] = xd[i] * yd[i];
}

void quotient(N_Vector x, N_Vector y, N_Vector z) {
  const double* xd = data(x);
  const double* yd = data(y);
  double* zd = data(z);
  for (Index i = 0, n = size(x); i < n; ++i) zd[i] = xd[i] / yd[i];
}

void scale(sunrealtype c, N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (Index i = 0, n = size(x); i < n; ++i) zd[i] = c * xd[i];
}

void absolute(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (Index i = 0, n = size(x); i < n; ++i) zd[i] = std::abs(xd[i]);
}

void inverse(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (Index i = 0, n = size(x); i < n; ++i) zd[i] = 1.0 / xd[i];
}

void add_constant(N_Vector x, sunrealtype b, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (Index i = 0, n = size(x); i < n; ++i) zd[i] = xd[i] + b;
}

sunrealtype dot_product(N_Vector x, N_Vector y) {
  const double* xd = data(x);
  const double* yd = data(y);
  double sum = 0.0;
  for (Index i = 0, n = size(x); i < n; ++i) sum += xd[i] * yd[i];
  return sum;
}

sunrealtype max_norm(N_Vector x) {
  const double* xd = data(x);
  double largest = 0.0;
  for (Index i = 0, n = size(x); i < n; ++i) largest = std::max(largest, std::abs(xd[i]));
  return largest;
}

// sum_i (x_i w_i)^2 in index order, as N_VWSqrSumLocal_Serial.
double weighted_square_sum(N_Vector x, N_Vector w) {
  const double* xd = data(x);
  const double* wd = data(w);
  double sum = 0.0;
  for (Index i = 0, n = size(x); i < n; ++i) {
    const double p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

sunrealtype wrms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w) / static_cast<double>(size(x)));
}

sunrealtype wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id) {
  const double* xd = data(x);
  const double* wd = data(w);
  const double* idd = data(id);
  double sum = 0.0;
  const Index n = size(x);
  for (Index i = 0; i < n; ++i) {
    if (!(idd[i] > 0.0)) continue;  // as SUNDIALS: only id_i > 0 counts
    const double p = xd[i] * wd[i];
    sum += p * p;
  }
  return std::sqrt(sum / static_cast<double>(n));
}

sunrealtype minimum(N_Vector x) {
  const double* xd = data(x);
  double smallest = xd[0];
  for (Index i = 1, n = size(x); i < n; ++i) smallest = std::min(smallest, xd[i]);
  return smallest;
}

sunrealtype wl2_norm(N_Vector x, N_Vector w) { return std::sqrt(weighted_square_sum(x, w)); }

sunrealtype l1_norm(N_Vector x) {
  const double* xd = data(x);
  double sum = 0.0;
  for (Index i = 0, n = size(x); i < n; ++i) sum += std::abs(xd[i]);
  return sum;
}

void compare(sunrealtype c, N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (Index i = 0, n = size(x); i < n; ++i) zd[i] = std::abs(xd[i]) >= c ? 1.0 : 0.0;
}

booleantype inverse_test(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  bool all_nonzero = true;
  for (Index i = 0, n = size(x); i < n; ++i) {
    if (xd[i] == 0.0) {
      all_nonzero = false;
    } else {
      zd[i] = 1.0 / xd[i];
    }
  }
  return all_nonzero ? SUNTRUE : SUNFALSE;
}

// z = sum_k c_k X_k, accumulated per element as the fall-back loop (a scale, then linear sums).
int linear_combination(int count, sunrealtype* c, N_Vector* X, N_Vector z) {
  double* zd = data(z);
  for (Index i = 0, n = size(z); i < n; ++i) {
    double sum = c[0] * data(X[0])[i];
    for (int k = 1; k < count; ++k) sum = c[k] * data(X[k])[i] + sum;
    zd[i] = sum;
  }
  return 0;
}

// Z_k = a_k x + Y_k.
int scale_add_multi(int count, sunrealtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  const double* xd = data(x);
  const Index n = size(x);
  for (int k = 0; k < count; ++k) {
    const double* yd = data(Y[k]);
    double* zd = data(Z[k]);
    for (Index i = 0; i < n; ++i) zd[i] = a[k] * xd[i] + yd[i];
  }
  return 0;
}

int linear_sum_array(int count, sunrealtype a, N_Vector* X, sunrealtype b, N_Vector* Y, N_Vector* Z) {
  for (int k = 0; k < count; ++k) linear_sum(a, X[k], b, Y[k], Z[k]);
  return 0;
}

int scale_array(int count, sunrealtype* c, N_Vector* X, N_Vector* Z) {
  for (int k = 0; k < count; ++k) scale(c[k], X[k], Z[k]);
  return 0;
}

int constant_array(int count, sunrealtype c, N_Vector* Z) {
  for (int k = 0; k < count; ++k) constant(c, Z[k]);
  return 0;
}

int wrms_norm_array(int count, N_Vector* X, N_Vector* W, sunrealtype* norms) {
  for (int k = 0; k < count; ++k) norms[k] = wrms_norm(X[k], W[k]);
  return 0;
}

}  // namespace

void use_compiled_serial_ops(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = constant;
  ops->nvprod = product;
  ops->nvdiv = quotient;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = add_constant;
  ops->nvdotprod = dot_product;
  ops->nvmaxnorm = max_norm;
  ops->nvwrmsnorm = wrms_norm;
  ops->nvwrmsnormmask = wrms_norm_mask;
  ops->nvmin = minimum;
  ops->nvwl2norm = wl2_norm;
  ops->nvl1norm = l1_norm;
  ops->nvcompare = compare;
  ops->nvinvtest = inverse_test;
  ops->nvlinearcombination = linear_combination;
  ops->nvscaleaddmulti = scale_add_multi;
  ops->nvlinearsumvectorarray = linear_sum_array;
  ops->nvscalevectorarray = scale_array;
  ops->nvconstvectorarray = constant_array;
  ops->nvwrmsnormvectorarray = wrms_norm_array;
  // Local reductions (used by the MPI-aware parts of SUNDIALS): the same kernels.
  ops->nvdotprodlocal = dot_product;
  ops->nvmaxnormlocal = max_norm;
  ops->nvminlocal = minimum;
  ops->nvl1normlocal = l1_norm;
  ops->nvinvtestlocal = inverse_test;
  ops->nvwsqrsumlocal = weighted_square_sum;
}

}  // namespace liftdyn::detail
