#include "src/core/time_function.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "src/core/conventions.h"
#include "src/core/invalid_input.h"

namespace shipmotion {

std::vector<double> TimeFunction::breakpoints() const { return {}; }

namespace {

void requireFinite(const std::string& where, const std::string& name, double value) {
  if (!std::isfinite(value)) throwInvalidInput(where, name, value, "finite");
}

// x - sin(x) without cancellation for small x (series below |x| = 1).
double xMinusSin(double x) {
  if (std::abs(x) >= 1.0) return x - std::sin(x);
  // x^3/3! - x^5/5! + x^7/7! - ...; |x| < 1 so 9 terms reach 1e-20 relative
  const double x2 = x * x;
  double term = x * x2 / 6.0;
  double sum = term;
  for (int k = 2; k <= 10; ++k) {
    term *= -x2 / ((2.0 * k) * (2.0 * k + 1.0));
    sum += term;
  }
  return sum;
}

// f = c
class Constant final : public TimeFunction {
 public:
  explicit Constant(double c) : c_(c) {}
  double value(double) const override { return c_; }
  double integral(double t) const override { return c_ * t; }
  double secondIntegral(double t) const override { return 0.5 * c_ * t * t; }
  bool isConstantOn(double, double) const override { return true; }

 private:
  double c_;
};

// f = a_k + b_k (t - t_k) on [t_k, t_k+1), f = a_left for t < t_0. the first and second
// integrals from 0 are kept at each knot, so that every evaluation is one local polynomial
// expansion about the knot on its left: exact, O(log n).
class PiecewiseLinear final : public TimeFunction {
 public:
  struct Piece {
    double t;  // knot (s)
    double a;  // value just right of the knot
    double b;  // slope on [t, next knot) (unit/s)
  };

  PiecewiseLinear(double a_left, std::vector<Piece> pieces, std::vector<double> breaks)
      : a_left_(a_left), breaks_(std::move(breaks)) {
    // a knot at t = 0 anchors the integrals (F = S = 0 there).
    std::vector<Piece> knots;
    const auto valueLeftOf = [&](size_t k, double t) {
      if (k == 0) return a_left;
      const Piece& p = pieces[k - 1];
      return p.a + p.b * (t - p.t);
    };
    bool have_zero = false;
    for (size_t k = 0; k <= pieces.size(); ++k) {
      const double next = k < pieces.size() ? pieces[k].t : INFINITY;
      if (!have_zero && next >= 0.0) {
        if (next != 0.0) {
          const double a0 = valueLeftOf(k, 0.0);
          const double b0 = k == 0 ? 0.0 : pieces[k - 1].b;
          knots.push_back({0.0, a0, b0});
        }
        have_zero = true;
      }
      if (k < pieces.size()) knots.push_back(pieces[k]);
    }
    knots_ = std::move(knots);
    const size_t n = knots_.size();
    F_.assign(n, 0.0);
    S_.assign(n, 0.0);
    size_t zero = 0;
    while (knots_[zero].t != 0.0) ++zero;
    // forward: expansion of piece k evaluated at the next knot
    for (size_t k = zero; k + 1 < n; ++k) {
      const double h = knots_[k + 1].t - knots_[k].t;
      const Piece& p = knots_[k];
      F_[k + 1] = F_[k] + p.a * h + 0.5 * p.b * h * h;
      S_[k + 1] = S_[k] + F_[k] * h + 0.5 * p.a * h * h + p.b * h * h * h / 6.0;
    }
    // backward: invert the same expansion
    for (size_t k = zero; k-- > 0;) {
      const double h = knots_[k + 1].t - knots_[k].t;
      const Piece& p = knots_[k];
      F_[k] = F_[k + 1] - (p.a * h + 0.5 * p.b * h * h);
      S_[k] = S_[k + 1] - F_[k] * h - 0.5 * p.a * h * h - p.b * h * h * h / 6.0;
    }
  }

  double value(double t) const override {
    const long k = locate(t);
    if (k < 0) return a_left_;
    const Piece& p = knots_[k];
    return p.a + p.b * (t - p.t);
  }

  double integral(double t) const override {
    const long k = locate(t);
    if (k < 0) return F_[0] + a_left_ * (t - knots_[0].t);
    const Piece& p = knots_[k];
    const double d = t - p.t;
    return F_[k] + p.a * d + 0.5 * p.b * d * d;
  }

  double secondIntegral(double t) const override {
    const long k = locate(t);
    if (k < 0) {
      const double d = t - knots_[0].t;
      return S_[0] + F_[0] * d + 0.5 * a_left_ * d * d;
    }
    const Piece& p = knots_[k];
    const double d = t - p.t;
    return S_[k] + F_[k] * d + 0.5 * p.a * d * d + p.b * d * d * d / 6.0;
  }

  std::vector<double> breakpoints() const override { return breaks_; }

  // the piece at t0 flat up to t1 (or t0 = t1), every knot up to t1 continuing it at the same
  // value, flat unless it is at t1
  bool isConstantOn(double t0, double t1) const override {
    const long k = locate(t0);
    if (k >= 0 && knots_[k].b != 0.0 && t1 > t0) return false;
    const double f0 = value(t0);
    for (size_t j = static_cast<size_t>(k + 1); j < knots_.size() && knots_[j].t <= t1; ++j) {
      if (knots_[j].a != f0 || (knots_[j].b != 0.0 && knots_[j].t < t1)) return false;
    }
    return true;
  }

  double before() const { return a_left_; }
  const std::vector<Piece>& knots() const { return knots_; }

 private:
  // index of the last knot <= t, or -1 left of all knots.
  long locate(double t) const {
    const auto it = std::upper_bound(knots_.begin(), knots_.end(), t,
                                     [](double x, const Piece& p) { return x < p.t; });
    return static_cast<long>(it - knots_.begin()) - 1;
  }

  double a_left_;
  std::vector<Piece> knots_;
  std::vector<double> F_;  // int_0^{t_k} f
  std::vector<double> S_;  // int_0^{t_k} (t_k - tau) f
  std::vector<double> breaks_;
};

// f = mean + A [c_s sin(w t) + c_c cos(w t)]: sine and cosine with any phase.
class Sinusoid final : public TimeFunction {
 public:
  Sinusoid(double mean, double amplitude, double omega, double c_s, double c_c)
      : mean_(mean), A_(amplitude), w_(omega), cs_(c_s), cc_(c_c) {}

  double value(double t) const override {
    return mean_ + A_ * (cs_ * std::sin(w_ * t) + cc_ * std::cos(w_ * t));
  }

  // int_0^t sin(w s) ds = 2 sin^2(w t/2)/w, int_0^t cos(w s) ds = sin(w t)/w
  double integral(double t) const override {
    const double half = std::sin(0.5 * w_ * t);
    return mean_ * t + A_ * (cs_ * 2.0 * half * half + cc_ * std::sin(w_ * t)) / w_;
  }

  // int_0^t (t-s) sin(w s) ds = (w t - sin w t)/w^2, int_0^t (t-s) cos(w s) ds =
  // 2 sin^2(w t/2)/w^2; both free of cancellation at small w t.
  double secondIntegral(double t) const override {
    const double half = std::sin(0.5 * w_ * t);
    return 0.5 * mean_ * t * t +
           A_ * (cs_ * xMinusSin(w_ * t) + cc_ * 2.0 * half * half) / (w_ * w_);
  }

  double mean() const { return mean_; }
  TimeFunctionTerms::Harmonic harmonic() const { return {w_, A_ * cs_, A_ * cc_}; }

 private:
  double mean_, A_, w_, cs_, cc_;
};

class Sum final : public TimeFunction {
 public:
  explicit Sum(std::vector<TimeFunctionPtr> terms) : terms_(std::move(terms)) {}
  double value(double t) const override {
    double s = 0.0;
    for (const auto& f : terms_) s += f->value(t);
    return s;
  }
  double integral(double t) const override {
    double s = 0.0;
    for (const auto& f : terms_) s += f->integral(t);
    return s;
  }
  double secondIntegral(double t) const override {
    double s = 0.0;
    for (const auto& f : terms_) s += f->secondIntegral(t);
    return s;
  }
  const std::vector<TimeFunctionPtr>& terms() const { return terms_; }

  std::vector<double> breakpoints() const override {
    std::vector<double> all;
    for (const auto& f : terms_) {
      const std::vector<double> b = f->breakpoints();
      all.insert(all.end(), b.begin(), b.end());
    }
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    return all;
  }
  bool isConstantOn(double t0, double t1) const override {
    return std::all_of(terms_.begin(), terms_.end(),
                       [&](const TimeFunctionPtr& f) { return f->isConstantOn(t0, t1); });
  }

 private:
  std::vector<TimeFunctionPtr> terms_;
};

class Scaled final : public TimeFunction {
 public:
  Scaled(double factor, TimeFunctionPtr f) : k_(factor), f_(std::move(f)) {}
  double value(double t) const override { return k_ * f_->value(t); }
  double integral(double t) const override { return k_ * f_->integral(t); }
  double secondIntegral(double t) const override { return k_ * f_->secondIntegral(t); }
  std::vector<double> breakpoints() const override { return f_->breakpoints(); }
  bool isConstantOn(double t0, double t1) const override { return f_->isConstantOn(t0, t1); }

  double factor() const { return k_; }
  const TimeFunction& inner() const { return *f_; }

 private:
  double k_;
  TimeFunctionPtr f_;
};

double checkedOmega(const std::string& where, double amplitude, double period, double phase,
                    double mean) {
  requireFinite(where, "amplitude", amplitude);
  requireFinite(where, "period", period);
  requireFinite(where, "phase_rad", phase);
  requireFinite(where, "mean", mean);
  if (period <= 0.0) throwInvalidInput(where, "period (s)", period, "> 0");
  return 2.0 * kPi / period;
}

// terms of a + b.
TimeFunctionTerms addTerms(const TimeFunctionTerms& x, const TimeFunctionTerms& y) {
  TimeFunctionTerms sum;
  sum.before = x.before + y.before;
  std::vector<double> knots;
  for (const auto& q : x.pieces) knots.push_back(q.t);
  for (const auto& q : y.pieces) knots.push_back(q.t);
  std::sort(knots.begin(), knots.end());
  knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
  for (double t : knots) {
    const auto [ax, bx] = evaluateLinearPart(x, t);
    const auto [ay, by] = evaluateLinearPart(y, t);
    sum.pieces.push_back({t, ax + ay, bx + by});
  }
  sum.harmonics = x.harmonics;
  sum.harmonics.insert(sum.harmonics.end(), y.harmonics.begin(), y.harmonics.end());
  return sum;
}

}  // namespace

std::optional<TimeFunctionTerms> decompose(const TimeFunction& f) {
  TimeFunctionTerms terms;
  if (const auto* c = dynamic_cast<const Constant*>(&f)) {
    terms.before = c->value(0.0);
    return terms;
  }
  if (const auto* pl = dynamic_cast<const PiecewiseLinear*>(&f)) {
    terms.before = pl->before();
    for (const auto& k : pl->knots()) terms.pieces.push_back({k.t, k.a, k.b});
    return terms;
  }
  if (const auto* s = dynamic_cast<const Sinusoid*>(&f)) {
    terms.before = s->mean();
    terms.harmonics.push_back(s->harmonic());
    return terms;
  }
  if (const auto* sum = dynamic_cast<const Sum*>(&f)) {
    for (const auto& term : sum->terms()) {
      const auto part = decompose(*term);
      if (!part) return std::nullopt;
      terms = addTerms(terms, *part);
    }
    return terms;
  }
  if (const auto* scaled = dynamic_cast<const Scaled*>(&f)) {
    auto inner = decompose(scaled->inner());
    if (!inner) return std::nullopt;
    const double k = scaled->factor();
    inner->before *= k;
    for (auto& q : inner->pieces) {
      q.a *= k;
      q.b *= k;
    }
    for (auto& h : inner->harmonics) {
      h.sin_coefficient *= k;
      h.cos_coefficient *= k;
    }
    return inner;
  }
  return std::nullopt;
}

TimeFunctionPtr makeFromTerms(const TimeFunctionTerms& terms) {
  requireFinite("makeFromTerms", "before", terms.before);
  std::vector<PiecewiseLinear::Piece> pieces;
  std::vector<double> breaks;
  double left_value = terms.before, left_slope = 0.0, left_t = 0.0;
  for (size_t k = 0; k < terms.pieces.size(); ++k) {
    const auto& q = terms.pieces[k];
    const std::string at = "pieces[" + std::to_string(k) + "]";
    requireFinite("makeFromTerms", at + ".t (s)", q.t);
    requireFinite("makeFromTerms", at + ".a", q.a);
    requireFinite("makeFromTerms", at + ".b", q.b);
    if (k > 0 && !(q.t > left_t)) {
      throwInvalidInput("makeFromTerms", at + ".t (s)", q.t,
                        "> the previous knot (strictly increasing)");
    }
    // a knot is a breakpoint where the value jumps or the slope changes
    const double left_limit = k == 0 ? left_value : left_value + left_slope * (q.t - left_t);
    if (q.a != left_limit || q.b != left_slope) breaks.push_back(q.t);
    pieces.push_back({q.t, q.a, q.b});
    left_value = q.a;
    left_slope = q.b;
    left_t = q.t;
  }
  TimeFunctionPtr linear =
      std::make_shared<PiecewiseLinear>(terms.before, std::move(pieces), std::move(breaks));
  if (terms.harmonics.empty()) return linear;
  std::vector<TimeFunctionPtr> all{linear};
  for (size_t k = 0; k < terms.harmonics.size(); ++k) {
    const auto& h = terms.harmonics[k];
    const std::string at = "harmonics[" + std::to_string(k) + "]";
    requireFinite("makeFromTerms", at + ".sin_coefficient", h.sin_coefficient);
    requireFinite("makeFromTerms", at + ".cos_coefficient", h.cos_coefficient);
    if (!(h.omega > 0.0) || !std::isfinite(h.omega)) {
      throwInvalidInput("makeFromTerms", at + ".omega (rad/s)", h.omega, "finite and > 0");
    }
    all.push_back(
        std::make_shared<Sinusoid>(0.0, 1.0, h.omega, h.sin_coefficient, h.cos_coefficient));
  }
  return std::make_shared<Sum>(std::move(all));
}

TimeFunctionPtr makeConstant(double value) {
  requireFinite("makeConstant", "value", value);
  return std::make_shared<Constant>(value);
}

TimeFunctionPtr makeStep(double time, double value, double before) {
  requireFinite("makeStep", "time (s)", time);
  requireFinite("makeStep", "value", value);
  requireFinite("makeStep", "before", before);
  return std::make_shared<PiecewiseLinear>(
      before, std::vector<PiecewiseLinear::Piece>{{time, value, 0.0}}, std::vector<double>{time});
}

TimeFunctionPtr makeRamp(double start, double duration, double from, double to) {
  requireFinite("makeRamp", "start (s)", start);
  requireFinite("makeRamp", "duration (s)", duration);
  requireFinite("makeRamp", "from", from);
  requireFinite("makeRamp", "to", to);
  if (duration < 0.0) throwInvalidInput("makeRamp", "duration (s)", duration, ">= 0");
  if (duration == 0.0) return makeStep(start, to, from);
  const double slope = (to - from) / duration;
  return std::make_shared<PiecewiseLinear>(
      from, std::vector<PiecewiseLinear::Piece>{{start, from, slope}, {start + duration, to, 0.0}},
      std::vector<double>{start, start + duration});
}

TimeFunctionPtr makeSine(double amplitude, double period, double phase_rad, double mean) {
  const double w = checkedOmega("makeSine", amplitude, period, phase_rad, mean);
  // sin(w t + p) = cos p sin(w t) + sin p cos(w t)
  return std::make_shared<Sinusoid>(mean, amplitude, w, std::cos(phase_rad), std::sin(phase_rad));
}

TimeFunctionPtr makeCosine(double amplitude, double period, double phase_rad, double mean) {
  const double w = checkedOmega("makeCosine", amplitude, period, phase_rad, mean);
  // cos(w t + p) = -sin p sin(w t) + cos p cos(w t)
  return std::make_shared<Sinusoid>(mean, amplitude, w, -std::sin(phase_rad), std::cos(phase_rad));
}

TimeFunctionPtr makeTable(std::vector<std::pair<double, double>> points) {
  if (points.empty()) {
    throw std::invalid_argument(
        "makeTable: points is empty; valid range: at least one (time, value) point");
  }
  for (size_t i = 0; i < points.size(); ++i) {
    const std::string at = "points[" + std::to_string(i) + "]";
    requireFinite("makeTable", at + ".time (s)", points[i].first);
    requireFinite("makeTable", at + ".value", points[i].second);
    if (i > 0 && !(points[i].first > points[i - 1].first)) {
      std::ostringstream range;
      range.precision(17);
      range << "> points[" << i - 1 << "].time = " << points[i - 1].first
            << " (times strictly increasing)";
      throwInvalidInput("makeTable", at + ".time (s)", points[i].first, range.str());
    }
  }
  std::vector<PiecewiseLinear::Piece> pieces;
  std::vector<double> breaks;
  for (size_t i = 0; i < points.size(); ++i) {
    const double slope = i + 1 < points.size() ? (points[i + 1].second - points[i].second) /
                                                     (points[i + 1].first - points[i].first)
                                               : 0.0;
    pieces.push_back({points[i].first, points[i].second, slope});
    breaks.push_back(points[i].first);
  }
  return std::make_shared<PiecewiseLinear>(points.front().second, std::move(pieces),
                                           std::move(breaks));
}

TimeFunctionPtr makeSum(std::vector<TimeFunctionPtr> terms) {
  for (size_t i = 0; i < terms.size(); ++i) {
    if (!terms[i]) {
      throw std::invalid_argument("makeSum: terms[" + std::to_string(i) +
                                  "] is null; valid: a non-null TimeFunctionPtr");
    }
  }
  return std::make_shared<Sum>(std::move(terms));
}

TimeFunctionPtr makeScaled(double factor, TimeFunctionPtr f) {
  requireFinite("makeScaled", "factor", factor);
  if (!f) throw std::invalid_argument("makeScaled: f is null; valid: a non-null TimeFunctionPtr");
  return std::make_shared<Scaled>(factor, std::move(f));
}

std::pair<double, double> evaluateLinearPart(const TimeFunctionTerms& terms, double t) {
  const auto& p = terms.pieces;
  const auto it = std::upper_bound(
      p.begin(), p.end(), t, [](double x, const TimeFunctionTerms::Piece& q) { return x < q.t; });
  if (it == p.begin()) return {terms.before, 0.0};
  const TimeFunctionTerms::Piece& q = *(it - 1);
  return {q.a + q.b * (t - q.t), q.b};
}

}  // namespace shipmotion
