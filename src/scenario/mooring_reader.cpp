// The scenario's mooring lines and fenders (issue 12): the moorings and fenders sections.
#include <set>
#include <stdexcept>
#include <string>

#include "src/core/output_files.h"
#include "src/scenario/input_checks.h"
#include "src/scenario/section_readers.h"

namespace shipmotion::scenario_input {

namespace {

// a table [[x, F], ...] (what: "extension_m, tension_N"): each row two numbers, both
// strictly increasing from the implicit origin [0, 0] (a first row [0, 0] may be written)
ElasticCurve readTable(const InputNode& node, const std::string& what) {
  node.requireSequence("a table [[" + what + "], ...]");
  node.check(node.size() > 0, "the table needs at least one row [" + what + "]");
  std::vector<CurvePoint> points;
  CurvePoint previous(0.0, 0.0);
  for (size_t i = 0; i < node.size(); ++i) {
    const InputNode row = node.element(i);
    const std::vector<double> v = row.asDoubles(2, "[" + what + "]");
    const bool origin = i == 0 && v[0] == 0.0 && v[1] == 0.0;
    if (!origin && !(v[0] > previous.first && v[1] > previous.second)) {
      row.fail("the table must increase strictly in both columns [" + what +
               "] from the row before [" + formatNumber(previous.first) + ", " +
               formatNumber(previous.second) + "] (it starts at [0, 0])");
    }
    points.emplace_back(v[0], v[1]);
    previous = points.back();
  }
  try {
    return ElasticCurve::table(points);
  } catch (const std::invalid_argument& error) {
    node.fail(error.what());
  }
}

// the elastic law: `stiffness` (N/m, > 0) or `table`, exactly one
ElasticCurve readCurve(const InputNode& item, const std::string& table_what) {
  const bool has_k = item.has("stiffness"), has_table = item.has("table");
  if (has_k && has_table) item.child("table", "").fail("give either stiffness or table, not both");
  if (has_table) return readTable(item.child("table", ""), table_what);
  const double k = rangedNumber(item, "stiffness", positive("N/m; or give a table"));
  return ElasticCurve::linear(k);
}

MooringSpec readMooring(const InputNode& node) {
  node.requireMap("mooring line {name, fairlead, anchor, length or pretension, ...}");
  node.checkKeys(
      {"name", "fairlead", "anchor", "length", "pretension", "stiffness", "table", "damping"});
  MooringSpec m;
  MooringLineParameters& line = m.line;
  const InputNode name = node.child("name", "mooring line name");
  line.name = name.asString();
  checkName(name, line.name, "a mooring line name");
  line.p_B_fairlead =
      node.child("fairlead", "[x, y, z] m in B, on the hull").asVector3("[x, y, z] m");
  line.p_W_anchor =
      node.child("anchor", "[x, y, z] m in W, the bollard or anchor").asVector3("[x, y, z] m");
  const bool has_length = node.has("length"), has_pretension = node.has("pretension");
  if (has_length && has_pretension)
    node.child("pretension", "").fail("give either length or pretension, not both");
  if (has_pretension) {
    m.pretension = rangedNumber(node, "pretension", positive("N"));
  } else {
    line.length = rangedNumber(node, "length", positive("m; or give a pretension in N"));
  }
  line.curve = readCurve(node, "extension_m, tension_N");
  line.damping = rangedNumberOr(node, "damping", nonNegative("N s/m"), 0.0);
  return m;
}

FenderSpec readFender(const InputNode& node) {
  node.requireMap("fender {name, position, normal, hull_point, stiffness or table, ...}");
  node.checkKeys({"name", "position", "normal", "hull_point", "stiffness", "table", "friction",
                  "friction_speed"});
  FenderSpec f;
  const InputNode name = node.child("name", "fender name");
  f.name = name.asString();
  checkName(name, f.name, "a fender name");
  f.p_W_face = node.child("position", "[x, y, z] m in W, on the uncompressed fender face")
                   .asVector3("[x, y, z] m");
  const InputNode normal = node.child("normal", "[x, y, z] in W, from the quay towards the ship");
  f.n_W = normal.asVector3("[x, y, z]");
  normal.check(f.n_W.norm() > 0.0, "the normal must be a non-zero vector");
  f.n_W.normalize();
  f.p_B_contact = node.child("hull_point", "[x, y, z] m in B, the hull's point on the fender")
                      .asVector3("[x, y, z] m");
  f.curve = readCurve(node, "deflection_m, force_N");
  f.friction = rangedNumberOr(node, "friction", nonNegative("(Coulomb coefficient)"), 0.0);
  f.friction_speed = rangedNumberOr(node, "friction_speed", positive("m/s"), 0.01);
  return f;
}

}  // namespace

std::vector<MooringSpec> readMoorings(const std::optional<InputNode>& node) {
  std::vector<MooringSpec> lines;
  if (!node || node->getYaml().IsNull()) return lines;
  node->requireSequence("list of mooring lines");
  std::set<std::string> names;
  for (size_t i = 0; i < node->size(); ++i) {
    const InputNode item = node->element(i);
    lines.push_back(readMooring(item));
    checkUniqueName(item, lines.back().line.name, "mooring line", &names);
  }
  return lines;
}

std::vector<FenderSpec> readFenders(const std::optional<InputNode>& node,
                                    const std::vector<MooringSpec>& moorings) {
  std::vector<FenderSpec> fenders;
  if (!node || node->getYaml().IsNull()) return fenders;
  node->requireSequence("list of fenders");
  // fenders and lines name the columns <name>_force_N and <name>_tension_N: keep them apart
  std::set<std::string> names;
  for (const MooringSpec& m : moorings) names.insert(m.line.name);
  for (size_t i = 0; i < node->size(); ++i) {
    const InputNode item = node->element(i);
    fenders.push_back(readFender(item));
    checkUniqueName(item, fenders.back().name, "fender or mooring line", &names);
  }
  return fenders;
}

}  // namespace shipmotion::scenario_input
