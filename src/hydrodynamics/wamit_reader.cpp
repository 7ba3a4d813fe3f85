#include "src/hydrodynamics/wamit_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace shipmotion {

namespace {

[[noreturn]] void failAt(const std::string& file, int line, const std::string& what) {
  throw std::invalid_argument(file + ":" + std::to_string(line) + ": " + what);
}

// the numeric rows of a WAMIT file: each with exactly `min_fields`..`max_fields` numbers;
// a first line that is not numeric is the header (NUMHDR = 1).
struct Row {
  int line = 0;
  std::vector<double> values;
};

std::vector<Row> readRows(const std::string& file, std::size_t min_fields, std::size_t max_fields,
                          const std::string& columns) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file + ": cannot be opened");
  std::vector<Row> rows;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    std::istringstream fields(text);
    std::vector<std::string> tokens;
    for (std::string t; fields >> t;) tokens.push_back(t);
    if (tokens.empty()) continue;
    Row row{line, {}};
    bool numeric = true;
    for (const auto& t : tokens) {
      char* end = nullptr;
      const double v = std::strtod(t.c_str(), &end);
      if (end == t.c_str() || *end != '\0') {
        numeric = false;
        break;
      }
      row.values.push_back(v);
    }
    if (!numeric && line == 1) continue;  // header line
    if (!numeric) failAt(file, line, "not a row of numbers (" + columns + "): \"" + text + "\"");
    if (row.values.size() < min_fields || row.values.size() > max_fields) {
      failAt(file, line,
             "expected " + columns + ", found " + std::to_string(row.values.size()) + " numbers");
    }
    for (std::size_t k = 0; k < row.values.size(); ++k) {
      if (!std::isfinite(row.values[k])) failAt(file, line, "not a finite number in " + columns);
    }
    rows.push_back(row);
  }
  if (rows.empty()) throw std::invalid_argument(file + ": no data rows (" + columns + ")");
  return rows;
}

int lengthPower(int i, int j, int base) {  // i, j modes 0..5 within a body
  return base + (i >= 3 ? 1 : 0) + (j >= 3 ? 1 : 0);
}

int modeIndex(const std::string& file, const Row& row, double value, int body, int& body_count) {
  const double rounded = std::round(value);
  if (rounded != value || rounded < 1) failAt(file, row.line, "mode index must be an integer >= 1");
  const int mode = static_cast<int>(rounded);
  body_count = std::max(body_count, (mode + 5) / 6);
  return (mode - 1) / 6 == body - 1 ? (mode - 1) % 6 : -1 - ((mode - 1) / 6);
}

struct PotBodies {
  std::vector<std::string> names;
  std::vector<Vector3> origins;
};

// bodies named in the .pot beside the numeric files: each "<name>.gdf" line followed by
// "XBODY(1) XBODY(2) XBODY(3) XBODY(4)"
PotBodies readPot(const std::string& pot) {
  PotBodies out;
  std::ifstream in(pot);
  std::string text;
  bool expect_origin = false;
  while (std::getline(in, text)) {
    std::istringstream fields(text);
    std::string first;
    fields >> first;
    if (expect_origin) {
      std::istringstream numbers(text);
      Vector3 p = Vector3::Zero();
      if (numbers >> p.x() >> p.y() >> p.z()) out.origins.push_back(p);
      expect_origin = false;
    }
    if (first.size() > 4 && first.compare(first.size() - 4, 4, ".gdf") == 0) {
      out.names.push_back(first.substr(0, first.size() - 4));
      expect_origin = true;
    }
  }
  return out;
}

std::string sibling(const std::filesystem::path& stem, const std::string& ext) {
  return stem.string() + ext;
}

}  // namespace

BemData readWamit(const std::string& path, const WamitReadOptions& options) {
  std::filesystem::path stem(path);
  if (stem.extension() == ".1") stem.replace_extension();
  BemData data;
  data.format = "wamit";
  data.file = sibling(stem, ".1");
  data.water_density = options.water_density;
  data.gravity = options.gravity;
  data.water_depth = options.water_depth;
  const double rho = options.water_density;
  const double g = options.gravity;
  const double L = options.ulen;
  if (!(L > 0.0) || !std::isfinite(L)) {
    throw std::invalid_argument(data.file + ": ULEN = " + std::to_string(L) + " must be > 0");
  }

  const PotBodies pot = readPot(sibling(stem, ".pot"));
  int body = options.body.index;
  if (!options.body.name.empty()) {
    const auto it = std::find(pot.names.begin(), pot.names.end(), options.body.name);
    if (it == pot.names.end()) {
      std::string list;
      for (const auto& b : pot.names) list += (list.empty() ? "" : ", ") + b;
      throw std::invalid_argument(sibling(stem, ".pot") + ": no body named \"" + options.body.name +
                                  "\"; bodies: " + (list.empty() ? "none (no .pot file)" : list));
    }
    body = static_cast<int>(it - pot.names.begin()) + 1;
  }
  if (body < 1) throw std::invalid_argument(data.file + ": body index must be >= 1");
  const auto b = static_cast<std::size_t>(body - 1);
  data.body_name = b < pot.names.size() ? pot.names[b] : "body " + std::to_string(body);
  if (b < pot.origins.size()) data.reference_point = pot.origins[b];

  // .1: periods in file order; frequencies must come out strictly increasing
  const std::string file1 = data.file;
  const auto rows1 = readRows(file1, 4, 5, "PER I J Abar [Bbar]");
  int body_count = 0;
  std::map<double, std::size_t> period_index;  // period -> index into data.omega
  std::vector<double> periods;
  std::vector<int> rows_per_period;
  for (const auto& row : rows1) {
    const double per = row.values[0];
    const int i = modeIndex(file1, row, row.values[1], body, body_count);
    const int j = modeIndex(file1, row, row.values[2], body, body_count);
    if (per == -1.0 || per == 0.0) {
      if (row.values.size() != 4 && row.values.size() != 5)
        failAt(file1, row.line, "bad limit row");
      auto& limit = per == 0.0 ? data.added_mass_infinite : data.added_mass_zero;
      if (!limit) limit = Matrix6::Zero();
      if (i >= 0 && j >= 0)
        (*limit)(i, j) = rho * std::pow(L, lengthPower(i, j, 3)) * row.values[3];
      continue;
    }
    if (!(per > 0.0))
      failAt(file1, row.line, "period PER = " + std::to_string(per) + " must be > 0, -1 or 0");
    if (row.values.size() != 5)
      failAt(file1, row.line, "expected PER I J Abar Bbar, found 4 numbers");
    auto it = period_index.find(per);
    if (it == period_index.end()) {
      const double omega = 2.0 * kPi / per;
      if (!data.omega.empty() && !(omega > data.omega.back())) {
        std::ostringstream out;
        out << "frequencies not strictly increasing: PER = " << per << " s (omega = " << omega
            << " rad/s) after omega = " << data.omega.back() << " rad/s";
        failAt(file1, row.line, out.str());
      }
      it = period_index.emplace(per, data.omega.size()).first;
      data.omega.push_back(omega);
      periods.push_back(per);
      data.added_mass.push_back(Matrix6::Zero());
      data.radiation_damping.push_back(Matrix6::Zero());
      rows_per_period.push_back(0);
    } else if (it->second + 1 != data.omega.size()) {
      failAt(file1, row.line,
             "PER = " + std::to_string(per) + " appears again after other periods");
    }
    ++rows_per_period[it->second];
    if (i < 0 || j < 0) continue;
    const double omega = data.omega[it->second];
    const double scale = rho * std::pow(L, lengthPower(i, j, 3));
    data.added_mass[it->second](i, j) = scale * row.values[3];
    data.radiation_damping[it->second](i, j) = scale * omega * row.values[4];
  }
  for (std::size_t k = 0; k < rows_per_period.size(); ++k) {
    if (rows_per_period[k] != rows_per_period.front()) {
      throw std::invalid_argument(file1 + ": PER = " + std::to_string(periods[k]) + " s has " +
                                  std::to_string(rows_per_period[k]) + " rows, the first period " +
                                  std::to_string(rows_per_period.front()) + " (truncated?)");
    }
  }
  if (body > body_count) {
    throw std::invalid_argument(file1 + ": body " + std::to_string(body) + " is outside 1.." +
                                std::to_string(body_count));
  }
  if (body_count > 1) {
    data.warnings.push_back(file1 + ": body " + data.body_name + " picked of " +
                            std::to_string(body_count) +
                            " bodies; its hydrodynamic coupling to the other bodies is dropped");
  }

  // excitation: .3 (diffraction), else .2 (Haskind)
  std::string file3 = sibling(stem, ".3");
  if (!std::filesystem::exists(file3)) file3 = sibling(stem, ".2");
  if (std::filesystem::exists(file3)) {
    const auto rows3 = readRows(file3, 7, 7, "PER BETA I Mod Pha Re Im");
    std::vector<double> betas;
    for (const auto& row : rows3) {
      const double beta = degToRad(row.values[1]);
      if (std::find(betas.begin(), betas.end(), beta) == betas.end()) betas.push_back(beta);
    }
    std::sort(betas.begin(), betas.end());
    data.headings = betas;
    std::vector<std::vector<ComplexVector6>> table(
        betas.size(), std::vector<ComplexVector6>(data.omega.size(), ComplexVector6::Zero()));
    std::vector<std::vector<int>> seen(betas.size(), std::vector<int>(data.omega.size(), 0));
    int count3 = 0;
    for (const auto& row : rows3) {
      const auto p = period_index.find(row.values[0]);
      if (p == period_index.end()) {
        failAt(file3, row.line,
               "period PER = " + std::to_string(row.values[0]) + " is not in " + file1);
      }
      const auto h = static_cast<std::size_t>(
          std::find(betas.begin(), betas.end(), degToRad(row.values[1])) - betas.begin());
      const int i = modeIndex(file3, row, row.values[2], body, count3);
      if (i < 0) continue;
      const double scale = rho * g * std::pow(L, i >= 3 ? 3 : 2);
      // e^(+i omega t) to e^(-i omega t): conjugate
      table[h][p->second](i) = scale * std::complex<double>(row.values[5], -row.values[6]);
      ++seen[h][p->second];
    }
    for (std::size_t h = 0; h < betas.size(); ++h) {
      for (std::size_t k = 0; k < data.omega.size(); ++k) {
        if (seen[h][k] == 0) {
          throw std::invalid_argument(
              file3 + ": no excitation for PER = " + std::to_string(periods[k]) + " s at heading " +
              std::to_string(radToDeg(betas[h])) + " deg (truncated?)");
        }
      }
    }
    data.excitation = table;
  }
  // the scattering part alone (WAMIT's .3sc, or .3 minus the Froude-Krylov .3fk) for the
  // excitation nonlinear_froude_krylov; WAMIT's .3 "diffraction" force is the whole excitation
  for (const std::string ext : {".3sc", ".3fk"}) {
    const std::string part_file = sibling(stem, ext);
    if (data.excitation.empty() || !data.diffraction.empty() || !std::filesystem::exists(part_file))
      continue;
    const auto rows = readRows(part_file, 7, 7, "PER BETA I Mod Pha Re Im");
    auto part = data.excitation;
    for (auto& row_h : part)
      for (auto& x : row_h) x.setZero();
    int count = 0;
    for (const auto& row : rows) {
      const auto p = period_index.find(row.values[0]);
      const auto h = std::find(data.headings.begin(), data.headings.end(), degToRad(row.values[1]));
      if (p == period_index.end() || h == data.headings.end())
        failAt(part_file, row.line, "period or heading not in " + file3);
      const int i = modeIndex(part_file, row, row.values[2], body, count);
      if (i < 0) continue;
      const double scale = rho * g * std::pow(L, i >= 3 ? 3 : 2);
      part[static_cast<std::size_t>(h - data.headings.begin())][p->second](i) =
          scale * std::complex<double>(row.values[5], -row.values[6]);
    }
    data.diffraction = part;
    if (ext == ".3fk") {
      data.froude_krylov = part;
      for (std::size_t hh = 0; hh < part.size(); ++hh)
        for (std::size_t k = 0; k < part[hh].size(); ++k)
          data.diffraction[hh][k] = data.excitation[hh][k] - part[hh][k];
    }
  }

  const std::string hst = sibling(stem, ".hst");
  if (std::filesystem::exists(hst)) {
    const auto rows = readRows(hst, 3, 3, "I J Cbar");
    Matrix6 c = Matrix6::Zero();
    int count = 0;
    for (const auto& row : rows) {
      const int i = modeIndex(hst, row, row.values[0], body, count);
      const int j = modeIndex(hst, row, row.values[1], body, count);
      if (i < 0 || j < 0) continue;
      c(i, j) = rho * g * std::pow(L, lengthPower(i, j, 2)) * row.values[2];
    }
    data.hydrostatic_stiffness = c;
  }
  if (data.omega.empty()) throw std::invalid_argument(file1 + ": no finite-period rows");
  checkBemData(data);
  return data;
}

}  // namespace shipmotion
