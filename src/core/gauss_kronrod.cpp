#include "src/core/gauss_kronrod.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace shipmotion {

namespace {

// Kronrod nodes (positive half, the last is 0); odd indices are the Gauss nodes.
constexpr double kXk[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                           0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                           0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                           0.207784955007898467600689403773245, 0.0};
constexpr double kWk[8] = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
// Gauss weights of the nodes kXk[1], kXk[3], kXk[5], kXk[7].
constexpr double kWg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                           0.381830050505118944950369775488975,
                           0.417959183673469387755102040816327};

struct Panel {
  double a, b;
  std::vector<double> value, error;  // K15 value and |K15 - G7| per component
};

// one K15/G7 panel of the vector integrand.
void rule(const VectorIntegrand& f, int n, double a, double b, std::vector<double>& k15,
          std::vector<double>& g7, std::vector<double>& buffer) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  k15.assign(n, 0.0);
  g7.assign(n, 0.0);
  buffer.resize(n);
  for (int j = 0; j < 8; ++j) {
    const int sides = j == 7 ? 1 : 2;
    for (int s = 0; s < sides; ++s) {
      f(c + (s == 0 ? h : -h) * kXk[j], buffer.data());
      for (int i = 0; i < n; ++i) {
        k15[i] += kWk[j] * buffer[i];
        if (j % 2 == 1) g7[i] += kWg[j / 2] * buffer[i];
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    k15[i] *= h;
    g7[i] *= h;
  }
}

}  // namespace

QuadratureResult integrateAdaptive(const VectorIntegrand& f, int dimension, double a, double b,
                                   const std::vector<double>& abs_tol, double rel_tol,
                                   int max_evaluations) {
  if (dimension <= 0 || static_cast<int>(abs_tol.size()) != dimension) {
    std::ostringstream out;
    out << "integrateAdaptive: dimension = " << dimension << " with " << abs_tol.size()
        << " tolerances; valid: dimension > 0 and one abs_tol per component";
    throw std::invalid_argument(out.str());
  }
  if (!std::isfinite(a) || !std::isfinite(b)) {
    throw std::invalid_argument("integrateAdaptive: limits must be finite");
  }
  const int n = dimension;
  std::vector<double> k15, g7, buffer;
  const auto makePanel = [&](double lo, double hi) {
    rule(f, n, lo, hi, k15, g7, buffer);
    Panel p{lo, hi, k15, std::vector<double>(n)};
    for (int i = 0; i < n; ++i) p.error[i] = std::abs(k15[i] - g7[i]);
    return p;
  };
  QuadratureResult result;
  std::vector<Panel> panels{makePanel(a, b)};
  result.evaluations = 15;
  while (true) {
    std::vector<double> total(n, 0.0), error(n, 0.0);
    for (const Panel& p : panels) {
      for (int i = 0; i < n; ++i) {
        total[i] += p.value[i];
        error[i] += p.error[i];
      }
    }
    bool converged = true;
    for (int i = 0; i < n; ++i) {
      if (error[i] > std::max(abs_tol[i], rel_tol * std::abs(total[i]))) converged = false;
    }
    if (converged || result.evaluations + 30 > max_evaluations) {
      result.value = total;
      result.error = error;
      return result;
    }
    // bisect the panel with the largest share of the worst component's error.
    size_t worst = 0;
    double worst_badness = -1.0;
    for (size_t k = 0; k < panels.size(); ++k) {
      double badness = 0.0;
      for (int i = 0; i < n; ++i) {
        const double tol = std::max({abs_tol[i], rel_tol * std::abs(total[i]), 1e-300});
        badness = std::max(badness, panels[k].error[i] / tol);
      }
      if (badness > worst_badness) {
        worst_badness = badness;
        worst = k;
      }
    }
    const double lo = panels[worst].a, hi = panels[worst].b, mid = 0.5 * (lo + hi);
    panels[worst] = makePanel(lo, mid);
    panels.push_back(makePanel(mid, hi));
    result.evaluations += 30;
  }
}

QuadratureResult integrateAdaptive(const std::function<double(double)>& f, double a, double b,
                                   double abs_tol, double rel_tol, int max_evaluations) {
  return integrateAdaptive([&](double t, double* out) { out[0] = f(t); }, 1, a, b, {abs_tol},
                           rel_tol, max_evaluations);
}

FixedRuleResult integrateFixed(const std::function<double(double)>& f, double a, double b,
                               int panels) {
  if (panels < 1) {
    throw std::invalid_argument("integrateFixed: panels = " + std::to_string(panels) +
                                " is invalid; valid range: >= 1");
  }
  FixedRuleResult sum;
  std::vector<double> k15, g7, buffer;
  const VectorIntegrand g = [&](double t, double* out) { out[0] = f(t); };
  const double h = (b - a) / panels;
  for (int k = 0; k < panels; ++k) {
    rule(g, 1, a + k * h, a + (k + 1) * h, k15, g7, buffer);
    sum.kronrod15 += k15[0];
    sum.gauss7 += g7[0];
  }
  return sum;
}

}  // namespace shipmotion
