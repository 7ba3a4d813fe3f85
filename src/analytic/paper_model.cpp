#include "src/analytic/paper_model.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

#include "src/core/gauss_kronrod.h"

namespace shipmotion {

namespace {

[[noreturn]] void throwInvalid(const std::string& name, double value, const std::string& range) {
  std::ostringstream out;
  out.precision(17);
  out << "PaperModel: " << name << " = " << value << " is invalid; valid range: " << range;
  throw std::invalid_argument(out.str());
}

void requireFinite(const std::string& name, double value) {
  if (!std::isfinite(value)) throwInvalid(name, value, "finite");
}

const char* const kAxisInertiaName[6] = {"m + m_x (kg)",        "m + m_y (kg)",
                                         "m + m_z (kg)",        "L_xx + L_x (kg m^2)",
                                         "L_yy + L_y (kg m^2)", "L_zz + L_z (kg m^2)"};

// f or zero.
TimeFunctionPtr orZero(const TimeFunctionPtr& f) { return f ? f : makeConstant(0.0); }

// collapse a sum into one piecewise-linear part plus harmonics when possible (fast evaluation).
TimeFunctionPtr collapse(const TimeFunctionPtr& f) {
  const auto terms = decompose(*f);
  return terms ? makeFromTerms(*terms) : f;
}

// true when f is piecewise constant: a step/table/sum with zero slopes and no harmonics.
bool isPiecewiseConstant(const TimeFunction& f) {
  const auto terms = decompose(f);
  if (!terms) return false;
  for (const auto& q : terms->pieces)
    if (q.b != 0.0) return false;
  for (const auto& h : terms->harmonics)
    if (h.sin_coefficient != 0.0 || h.cos_coefficient != 0.0) return false;
  return true;
}

}  // namespace

PaperLeverArms leverArmsFromPosition(const Vector3& p_GC) {
  // weight -P z_B at p_GC: moment p_GC x (-P z_B) = P (-y_n, x_n, 0)
  return {-p_GC.y(), p_GC.x(), 0.0};
}

PaperModel::PaperModel(PaperModelInput input, PaperModelOptions options)
    : input_(std::move(input)), options_(options) {
  const PaperModelInput& in = input_;
  const std::pair<const char*, double> scalars[] = {
      {"m (kg)", in.m},           {"m_x (kg)", in.m_x},       {"m_y (kg)", in.m_y},
      {"m_z (kg)", in.m_z},       {"L_xx (kg m^2)", in.L_xx}, {"L_yy (kg m^2)", in.L_yy},
      {"L_zz (kg m^2)", in.L_zz}, {"L_x (kg m^2)", in.L_x},   {"L_y (kg m^2)", in.L_y},
      {"L_z (kg m^2)", in.L_z},   {"rho (kg/m^3)", in.rho},   {"g (m/s^2)", in.g},
      {"V (m^3)", in.V},          {"x1 (m)", in.x1},          {"y1 (m)", in.y1},
      {"z1 (m)", in.z1}};
  for (const auto& [name, value] : scalars) requireFinite(name, value);
  if (in.rho <= 0.0) throwInvalid("rho (kg/m^3)", in.rho, "> 0");
  if (in.g <= 0.0) throwInvalid("g (m/s^2)", in.g, "> 0");
  if (in.V < 0.0) throwInvalid("V (m^3)", in.V, ">= 0");
  const double F_g = in.F_g.value_or(in.m * in.g);
  requireFinite("F_g (N)", F_g);
  if (!(options_.rel_tol >= 0.0) || !std::isfinite(options_.rel_tol)) {
    throwInvalid("options.rel_tol", options_.rel_tol, "finite and >= 0");
  }
  if (!(options_.abs_tol >= 0.0) || !std::isfinite(options_.abs_tol)) {
    throwInvalid("options.abs_tol", options_.abs_tol, "finite and >= 0");
  }
  if (options_.rel_tol == 0.0 && options_.abs_tol == 0.0) {
    throwInvalid("options.rel_tol", 0.0, "> 0 when options.abs_tol = 0");
  }
  if (options_.max_evaluations_per_interval < 30) {
    throwInvalid("options.max_evaluations_per_interval", options_.max_evaluations_per_interval,
                 ">= 30");
  }

  base_inertia_ << in.m + in.m_x, in.m + in.m_y, in.m + in.m_z, in.L_xx + in.L_x, in.L_yy + in.L_y,
      in.L_zz + in.L_z;

  // right-hand sides of eq. (1), axis by axis; the cargo weight and its moments about G
  std::vector<TimeFunctionPtr> heave{makeConstant(in.rho * in.g * in.V - F_g), orZero(in.F_z1),
                                     orZero(in.F_z2)};
  std::vector<TimeFunctionPtr> roll{orZero(in.M_kr), makeConstant(-in.rho * in.g * in.V * in.x1),
                                    orZero(in.M_x1), orZero(in.M_x2)};
  std::vector<TimeFunctionPtr> pitch{orZero(in.M_diff), makeConstant(-in.rho * in.g * in.V * in.y1),
                                     orZero(in.M_y1), orZero(in.M_y2)};
  std::vector<TimeFunctionPtr> yaw{orZero(in.M_z), makeConstant(-in.rho * in.g * in.V * in.z1),
                                   orZero(in.M_z1), orZero(in.M_z2)};
  for (size_t n = 0; n < in.cargo.size(); ++n) {
    const PaperCargoItem& item = in.cargo[n];
    const std::string at = "cargo[" + std::to_string(n) + "]";
    if (!item.weight) {
      throw std::invalid_argument("PaperModel: " + at +
                                  ".weight is null; valid: a TimeFunction P_n(t) (N)");
    }
    requireFinite(at + ".lever.x2n (m)", item.lever.x2n);
    requireFinite(at + ".lever.y2n (m)", item.lever.y2n);
    requireFinite(at + ".lever.z2n (m)", item.lever.z2n);
    for (int i = 0; i < 3; ++i) {
      requireFinite(at + ".p_GC[" + std::to_string(i) + "] (m)", item.p_GC[i]);
      requireFinite(at + ".size[" + std::to_string(i) + "] (m)", item.size[i]);
      if (item.size[i] < 0.0)
        throwInvalid(at + ".size[" + std::to_string(i) + "] (m)", item.size[i], ">= 0");
    }
    heave.push_back(makeScaled(-1.0, item.weight));
    roll.push_back(makeScaled(item.lever.x2n, item.weight));
    pitch.push_back(makeScaled(item.lever.y2n, item.weight));
    yaw.push_back(makeScaled(item.lever.z2n, item.weight));
    // m_n(t) = P_n(t)/g unless given
    cargo_mass_.push_back(collapse(item.mass ? item.mass : makeScaled(1.0 / in.g, item.weight)));
    // inertia gained per kg on board: own block k^2 plus parallel-axis d^2 (PHYSICS.md 2)
    const Vector3 s2 = item.size.cwiseProduct(item.size) / 12.0;
    const Vector3 d2 = item.p_GC.cwiseProduct(item.p_GC);
    Vector6 factor;
    factor << 1.0, 1.0, 1.0, s2.y() + s2.z() + d2.y() + d2.z(), s2.x() + s2.z() + d2.x() + d2.z(),
        s2.x() + s2.y() + d2.x() + d2.y();
    cargo_inertia_factor_.push_back(factor);
    if (!isPiecewiseConstant(*cargo_mass_.back())) closed_form_ = false;
    for (double t : cargo_mass_.back()->breakpoints())
      if (t > 0.0) mass_events_.push_back(t);
  }
  rhs_ = {collapse(makeSum({orZero(in.F_x1), orZero(in.F_x2)})),
          collapse(makeSum({orZero(in.F_y1), orZero(in.F_y2)})),
          collapse(makeSum(heave)),
          collapse(makeSum(roll)),
          collapse(makeSum(pitch)),
          collapse(makeSum(yaw))};
  std::sort(mass_events_.begin(), mass_events_.end());
  mass_events_.erase(std::unique(mass_events_.begin(), mass_events_.end()), mass_events_.end());
  // the inertia must stay > 0 on [0, inf): check at 0 and at every mass event
  calcInertia(0.0);
  for (double t : mass_events_) calcInertia(t);
}

Vector6 PaperModel::calcRightHandSide(double t) const {
  Vector6 f;
  for (int i = 0; i < 6; ++i) f[i] = rhs_[i]->value(t);
  return f;
}

Vector6 PaperModel::calcInertia(double t) const {
  Vector6 inertia = base_inertia_;
  for (size_t n = 0; n < cargo_mass_.size(); ++n) {
    inertia += cargo_mass_[n]->value(t) * cargo_inertia_factor_[n];
  }
  for (int i = 0; i < 6; ++i) {
    if (!(inertia[i] > 0.0)) {
      std::ostringstream range;
      range << "> 0 at every time (here t = " << t << " s, with the cargo on board)";
      throwInvalid(kAxisInertiaName[i], inertia[i], range.str());
    }
  }
  return inertia;
}

PaperModelResult PaperModel::calcMotion(const std::vector<double>& times) const {
  for (size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k]) || times[k] < 0.0) {
      throwInvalid("times[" + std::to_string(k) + "] (s)", times[k], "finite and >= 0");
    }
  }
  const size_t n = times.size();
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return times[a] < times[b]; });

  PaperModelResult result;
  result.closed_form = closed_form_;
  result.history.time = times;
  result.history.eta.assign(n, Vector6::Zero());
  result.history.rates.assign(n, Vector6::Zero());
  result.eta_error.assign(n, Vector6::Zero());
  result.rate_error.assign(n, Vector6::Zero());

  if (closed_form_) {
    // piecewise-constant inertia D_j on [e_j, e_j+1): eqs. (2)-(3) exact through F and S,
    // v(t) = v_j + (F(t) - F(e_j))/D_j, x(t) = x_j + v_j (t - e_j) + (S(t) - S(e_j) - F(e_j)(t -
    // e_j))/D_j
    double e = 0.0;
    size_t next_event = 0;
    Vector6 v_e = Vector6::Zero(), x_e = Vector6::Zero(), F_e = Vector6::Zero(),
            S_e = Vector6::Zero();
    Vector6 D = calcInertia(0.0);
    const auto evaluate = [&](double t, Vector6& x, Vector6& v) {
      const double h = t - e;
      for (int i = 0; i < 6; ++i) {
        const double F = rhs_[i]->integral(t), S = rhs_[i]->secondIntegral(t);
        v[i] = v_e[i] + (F - F_e[i]) / D[i];
        x[i] = x_e[i] + v_e[i] * h + (S - S_e[i] - F_e[i] * h) / D[i];
      }
    };
    for (size_t k : order) {
      const double t = times[k];
      while (next_event < mass_events_.size() && mass_events_[next_event] <= t) {
        const double t_event = mass_events_[next_event++];
        Vector6 x, v;
        evaluate(t_event, x, v);
        x_e = x;
        v_e = v;
        e = t_event;
        for (int i = 0; i < 6; ++i) {
          F_e[i] = rhs_[i]->integral(e);
          S_e[i] = rhs_[i]->secondIntegral(e);
        }
        D = calcInertia(e);
      }
      evaluate(t, result.history.eta[k], result.history.rates[k]);
    }
    return result;
  }

  // continuously varying inertia: G7-K15 from node to node (query times and breakpoints),
  // carrying v and x: x(t2) = x(t1) + v(t1) h + int_t1^t2 (t2 - tau) a(tau) dtau.
  std::vector<double> breaks;
  for (const auto& f : rhs_) {
    const auto b = f->breakpoints();
    breaks.insert(breaks.end(), b.begin(), b.end());
  }
  for (const auto& f : cargo_mass_) {
    const auto b = f->breakpoints();
    breaks.insert(breaks.end(), b.begin(), b.end());
  }
  std::sort(breaks.begin(), breaks.end());
  Vector6 v = Vector6::Zero(), x = Vector6::Zero(), v_err = Vector6::Zero(),
          x_err = Vector6::Zero();
  double t1 = 0.0;
  size_t next_break = 0;
  const auto advance = [&](double t2) {
    if (t2 <= t1) return;
    const double h = t2 - t1;
    const VectorIntegrand integrand = [&](double tau, double* out) {
      const Vector6 a = calcRightHandSide(tau).cwiseQuotient(calcInertia(tau));
      for (int i = 0; i < 6; ++i) {
        out[i] = a[i];
        out[6 + i] = (t2 - tau) * a[i];
      }
    };
    std::vector<double> abs_tol(12);
    for (int i = 0; i < 6; ++i) {
      abs_tol[i] = options_.abs_tol * h;
      abs_tol[6 + i] = options_.abs_tol * h * h;
    }
    const QuadratureResult q = integrateAdaptive(integrand, 12, t1, t2, abs_tol, options_.rel_tol,
                                                 options_.max_evaluations_per_interval);
    for (int i = 0; i < 6; ++i) {
      x[i] += v[i] * h + q.value[6 + i];
      x_err[i] += v_err[i] * h + q.error[6 + i];
      v[i] += q.value[i];
      v_err[i] += q.error[i];
    }
    t1 = t2;
  };
  for (size_t k : order) {
    const double t = times[k];
    while (next_break < breaks.size() && breaks[next_break] < t) advance(breaks[next_break++]);
    advance(t);
    result.history.eta[k] = x;
    result.history.rates[k] = v;
    result.eta_error[k] = x_err;
    result.rate_error[k] = v_err;
  }
  return result;
}

void PaperModel::calcDisplacementBatch(Dof dof, const double* times, double* out, size_t n) const {
  if (!mass_events_.empty() || !closed_form_) {
    throw std::logic_error("PaperModel::calcDisplacementBatch needs constant inertia");
  }
  const double inverse = 1.0 / calcInertia(0.0)[dof];
  const TimeFunction& f = *rhs_[dof];
  // eq. (3) with constant inertia: x(t) = S(t) / D
  for (size_t k = 0; k < n; ++k) out[k] = f.secondIntegral(times[k]) * inverse;
}

}  // namespace shipmotion
