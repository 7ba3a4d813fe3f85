#include "src/hydrodynamics/capytaine_reader.h"

#include <netcdf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace shipmotion {

namespace {

const std::array<std::string, 6> kDofNames = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};

class NcFile {
 public:
  explicit NcFile(std::string path) : path_(std::move(path)) {
    const int status = nc_open(path_.c_str(), NC_NOWRITE, &id_);
    if (status != NC_NOERR) {
      throw std::invalid_argument(path_ + ": cannot be read as netCDF: " + nc_strerror(status));
    }
  }
  ~NcFile() { nc_close(id_); }
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;

  [[noreturn]] void fail(const std::string& variable, const std::string& what) const {
    throw std::invalid_argument(path_ + ": " + variable + ": " + what);
  }

  bool has(const std::string& name) const {
    int var = 0;
    return nc_inq_varid(id_, name.c_str(), &var) == NC_NOERR;
  }

  // the variable's dimension names and sizes
  std::vector<std::pair<std::string, std::size_t>> dims(const std::string& name) const {
    const int var = varId(name);
    int ndims = 0;
    check(name, nc_inq_varndims(id_, var, &ndims));
    std::vector<int> ids(static_cast<std::size_t>(ndims));
    check(name, nc_inq_vardimid(id_, var, ids.data()));
    std::vector<std::pair<std::string, std::size_t>> out;
    for (int d : ids) {
      char dim_name[NC_MAX_NAME + 1] = {};
      std::size_t length = 0;
      check(name, nc_inq_dim(id_, d, dim_name, &length));
      out.emplace_back(dim_name, length);
    }
    return out;
  }

  std::vector<double> doubles(const std::string& name) const {
    const int var = varId(name);
    std::size_t count = 1;
    for (const auto& d : dims(name)) count *= d.second;
    std::vector<double> values(count);
    if (count > 0) check(name, nc_get_var_double(id_, var, values.data()));
    return values;
  }

  // rows of a (n, string length) char variable, trailing NULs removed
  std::vector<std::string> strings(const std::string& name) const {
    const auto d = dims(name);
    const int var = varId(name);
    std::size_t count = 1;
    for (const auto& dd : d) count *= dd.second;
    std::string text(count, '\0');
    if (count > 0) check(name, nc_get_var_text(id_, var, text.data()));
    const std::size_t width = d.empty() ? count : d.back().second;
    std::vector<std::string> out;
    for (std::size_t start = 0; width > 0 && start < count; start += width) {
      std::string row = text.substr(start, width);
      row.erase(std::find(row.begin(), row.end(), '\0'), row.end());
      out.push_back(row);
    }
    return out;
  }

  double scalar(const std::string& name) const {
    const auto values = doubles(name);
    if (values.size() != 1)
      fail(name, "one value expected, found " + std::to_string(values.size()));
    return values[0];
  }

 private:
  int varId(const std::string& name) const {
    int var = 0;
    if (nc_inq_varid(id_, name.c_str(), &var) != NC_NOERR) fail(name, "variable missing");
    return var;
  }
  void check(const std::string& name, int status) const {
    if (status != NC_NOERR) fail(name, std::string("cannot be read: ") + nc_strerror(status));
  }

  std::string path_;
  int id_ = -1;
};

// a variable read whole, indexed by dimension name
class NcArray {
 public:
  NcArray(const NcFile& file, const std::string& name,
          const std::vector<std::string>& expected_dims)
      : name_(name), values_(file.doubles(name)) {
    const auto dims = file.dims(name);
    if (dims.size() != expected_dims.size()) {
      file.fail(name, "expected dimensions (" + join(expected_dims) + "), found " +
                          std::to_string(dims.size()) + " dimensions");
    }
    strides_.assign(dims.size(), 0);
    std::size_t stride = 1;
    for (std::size_t k = dims.size(); k-- > 0;) {
      const auto it = std::find(expected_dims.begin(), expected_dims.end(), dims[k].first);
      if (it == expected_dims.end()) {
        file.fail(name, "unexpected dimension " + dims[k].first + "; expected (" +
                            join(expected_dims) + ")");
      }
      const auto position = static_cast<std::size_t>(it - expected_dims.begin());
      strides_[position] = stride;
      sizes_[dims[k].first] = dims[k].second;
      stride *= dims[k].second;
    }
  }
  // indices in the order of expected_dims
  double at(std::initializer_list<std::size_t> index) const {
    std::size_t offset = 0;
    std::size_t k = 0;
    for (std::size_t i : index) offset += i * strides_[k++];
    return values_[offset];
  }
  std::size_t size(const std::string& dim) const { return sizes_.at(dim); }

 private:
  static std::string join(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
  }
  std::string name_;
  std::vector<double> values_;
  std::vector<std::size_t> strides_;
  std::map<std::string, std::size_t> sizes_;
};

struct DofName {
  std::string body;
  int dof = -1;  // 0..5
};

DofName parseDof(const NcFile& file, const std::string& variable, const std::string& text,
                 const std::string& single_body) {
  DofName out;
  std::string dof = text;
  const auto split = text.rfind("__");
  if (split != std::string::npos) {
    out.body = text.substr(0, split);
    dof = text.substr(split + 2);
  } else {
    out.body = single_body;
  }
  const auto it = std::find(kDofNames.begin(), kDofNames.end(), dof);
  if (it == kDofNames.end()) {
    file.fail(variable, "dof \"" + text + "\" is not one of Surge, Sway, Heave, Roll, Pitch, Yaw");
  }
  out.dof = static_cast<int>(it - kDofNames.begin());
  return out;
}

}  // namespace

BemData readCapytaine(const std::string& path, const CapytaineReadOptions& options) {
  const NcFile file(path);
  BemData data;
  data.file = path;
  data.format = "capytaine";

  const std::string file_body =
      file.has("body_name") ? file.strings("body_name").front() : std::string("body");
  const auto radiating = file.strings("radiating_dof");
  const auto influenced = file.strings("influenced_dof");
  std::vector<DofName> rad_dofs;
  std::vector<DofName> inf_dofs;
  std::vector<std::string> bodies;
  for (const auto& t : radiating) {
    rad_dofs.push_back(parseDof(file, "radiating_dof", t, file_body));
    if (std::find(bodies.begin(), bodies.end(), rad_dofs.back().body) == bodies.end())
      bodies.push_back(rad_dofs.back().body);
  }
  for (const auto& t : influenced)
    inf_dofs.push_back(parseDof(file, "influenced_dof", t, file_body));

  const BemBodySelector& sel = options.body;
  if (sel.name.empty()) {
    if (sel.index < 1 || sel.index > static_cast<int>(bodies.size())) {
      file.fail("radiating_dof", "body index " + std::to_string(sel.index) + " is outside 1.." +
                                     std::to_string(bodies.size()));
    }
    data.body_name = bodies[static_cast<std::size_t>(sel.index - 1)];
  } else {
    if (std::find(bodies.begin(), bodies.end(), sel.name) == bodies.end()) {
      std::string list;
      for (const auto& b : bodies) list += (list.empty() ? "" : ", ") + b;
      file.fail("radiating_dof", "no body named \"" + sel.name + "\"; bodies: " + list);
    }
    data.body_name = sel.name;
  }
  if (bodies.size() > 1) {
    data.warnings.push_back(path + ": body " + data.body_name + " picked of " +
                            std::to_string(bodies.size()) +
                            " bodies; its hydrodynamic coupling to the other bodies is dropped");
  }

  std::array<int, 6> rad_index;
  std::array<int, 6> inf_index;
  rad_index.fill(-1);
  inf_index.fill(-1);
  for (std::size_t k = 0; k < rad_dofs.size(); ++k)
    if (rad_dofs[k].body == data.body_name) rad_index[rad_dofs[k].dof] = static_cast<int>(k);
  for (std::size_t k = 0; k < inf_dofs.size(); ++k)
    if (inf_dofs[k].body == data.body_name) inf_index[inf_dofs[k].dof] = static_cast<int>(k);
  for (int d = 0; d < 6; ++d) {
    if (rad_index[d] < 0 || inf_index[d] < 0) {
      data.warnings.push_back(path + ": body " + data.body_name + " has no " + kDofNames[d] +
                              " dof in the file; its coefficients are zero");
    }
  }

  const std::vector<double> file_omega = file.doubles("omega");
  data.water_density = file.scalar("rho");
  data.gravity = file.scalar("g");
  data.water_depth = file.scalar("water_depth");
  if (std::isinf(data.water_depth)) data.water_depth = INFINITY;
  if (file.has("rotation_center")) {
    const auto c = file.doubles("rotation_center");
    if (c.size() != 3) file.fail("rotation_center", "3 values expected");
    data.reference_point = Vector3(c[0], c[1], c[2]);
  } else if (options.reference_point) {
    data.reference_point = *options.reference_point;
  } else {
    file.fail("rotation_center",
              "variable missing and no reference point given (hydrodynamics.reference_point)");
  }

  const std::vector<std::string> matrix_dims = {"omega", "radiating_dof", "influenced_dof"};
  const NcArray added_mass(file, "added_mass", matrix_dims);
  const NcArray damping(file, "radiation_damping", matrix_dims);
  const std::size_t n_file = file_omega.size();
  if (added_mass.size("omega") != n_file || damping.size("omega") != n_file)
    file.fail("added_mass", "its omega dimension differs from omega's");
  // Capytaine marks a frequency it could not solve (e.g. the lowest ones at finite depth)
  // with NaN in every radiation coefficient: such a frequency is dropped with a warning.
  // Any other NaN is an error (checkBemData).
  std::vector<std::size_t> rows;  // file index of each frequency kept
  std::string dropped;
  for (std::size_t i = 0; i < n_file; ++i) {
    bool all_nan = true;
    for (std::size_t r = 0; r < radiating.size() && all_nan; ++r)
      for (std::size_t c = 0; c < influenced.size() && all_nan; ++c)
        all_nan = std::isnan(added_mass.at({i, r, c})) && std::isnan(damping.at({i, r, c}));
    if (all_nan) {
      std::ostringstream out;
      out << (dropped.empty() ? "" : ", ") << file_omega[i];
      dropped += out.str();
    } else {
      rows.push_back(i);
      data.omega.push_back(file_omega[i]);
    }
  }
  if (!dropped.empty()) {
    data.warnings.push_back(
        path + ": added_mass and radiation_damping are NaN (not solved) at omega = " + dropped +
        " rad/s: these frequencies are dropped");
  }
  const std::size_t n = data.omega.size();
  for (std::size_t i : rows) {
    Matrix6 a = Matrix6::Zero();
    Matrix6 b = Matrix6::Zero();
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 6; ++c) {
        if (rad_index[c] < 0 || inf_index[r] < 0) continue;
        const auto ic = static_cast<std::size_t>(rad_index[c]);
        const auto ir = static_cast<std::size_t>(inf_index[r]);
        a(r, c) = added_mass.at({i, ic, ir});
        b(r, c) = damping.at({i, ic, ir});
      }
    }
    data.added_mass.push_back(a);
    data.radiation_damping.push_back(b);
  }

  data.headings = file.doubles("wave_direction");
  const std::vector<std::string> force_dims = {"complex", "omega", "wave_direction",
                                               "influenced_dof"};
  const auto readForce = [&](const std::string& name) {
    const NcArray force(file, name, force_dims);
    if (force.size("complex") != 2) file.fail(name, "complex dimension must be [re, im]");
    std::vector<std::vector<ComplexVector6>> table(data.headings.size(),
                                                   std::vector<ComplexVector6>(n));
    for (std::size_t h = 0; h < data.headings.size(); ++h) {
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = rows[k];
        ComplexVector6 x = ComplexVector6::Zero();
        for (int r = 0; r < 6; ++r) {
          if (inf_index[r] < 0) continue;
          const auto ir = static_cast<std::size_t>(inf_index[r]);
          x(r) = {force.at({0, i, h, ir}), force.at({1, i, h, ir})};
        }
        table[h][k] = x;
      }
    }
    return table;
  };
  if (file.has("complex")) {
    const auto parts = file.strings("complex");
    if (parts.size() != 2 || parts[0] != "re" || parts[1] != "im")
      file.fail("complex", "expected the labels [re, im]");
  }
  data.diffraction = readForce("diffraction_force");
  data.froude_krylov = readForce("Froude_Krylov_force");
  data.excitation = data.diffraction;
  for (std::size_t h = 0; h < data.headings.size(); ++h)
    for (std::size_t i = 0; i < n; ++i) data.excitation[h][i] += data.froude_krylov[h][i];

  if (file.has("hydrostatic_stiffness")) {
    const NcArray c(file, "hydrostatic_stiffness", {"influenced_dof", "radiating_dof"});
    Matrix6 k = Matrix6::Zero();
    for (int r = 0; r < 6; ++r)
      for (int col = 0; col < 6; ++col)
        if (inf_index[r] >= 0 && rad_index[col] >= 0)
          k(r, col) = c.at(
              {static_cast<std::size_t>(inf_index[r]), static_cast<std::size_t>(rad_index[col])});
    data.hydrostatic_stiffness = k;
  }
  checkBemData(data);
  return data;
}

}  // namespace shipmotion
