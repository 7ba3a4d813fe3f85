// The few netCDF functions the Capytaine reader calls, loaded from the netCDF library only
// when a file is first read. Linking libnetcdf pulled in about forty shared libraries (HDF5,
// curl, TLS, Kerberos, ICU) whose relocations the dynamic loader resolved at every start of
// the program, BEM data or not: about 16 ms of each process (measured with perf stat on a
// program linked with and without them). The definitions carry netcdf.h's own declarations,
// so that a signature that drifts from the header is a compile error.
#include <dlfcn.h>
#include <netcdf.h>

#include <mutex>
#include <string>

#ifndef SHIPMOTION_NETCDF_LIBRARY
#error "SHIPMOTION_NETCDF_LIBRARY (the netCDF shared library's path) is set by CMakeLists.txt"
#endif

namespace {

// returned by the functions below when the library cannot be loaded (not a netCDF code)
constexpr int kLibraryMissing = -1000;

struct NetcdfLibrary {
  void* handle = nullptr;
  std::string error;  // why the library could not be loaded, empty when it was
};

const NetcdfLibrary& library() {
  static NetcdfLibrary loaded;
  static std::once_flag once;
  std::call_once(once, [] {
    loaded.handle = dlopen(SHIPMOTION_NETCDF_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    if (loaded.handle == nullptr) {
      const char* why = dlerror();
      loaded.error =
          std::string("the netCDF library " SHIPMOTION_NETCDF_LIBRARY " cannot be loaded: ") +
          (why != nullptr ? why : "unknown reason");
    }
  });
  return loaded;
}

// the library's own definition of `name` with the type of F (null when it is missing)
template <typename F>
F* resolve(const char* name) {
  const NetcdfLibrary& netcdf = library();
  if (netcdf.handle == nullptr) return nullptr;
  return reinterpret_cast<F*>(dlsym(netcdf.handle, name));
}

// calls `function` (resolved once by its caller) with args, or returns kLibraryMissing
template <typename F, typename... Args>
int forward(F* function, Args... args) {
  return function != nullptr ? function(args...) : kLibraryMissing;
}

}  // namespace

extern "C" {

int nc_open(const char* path, int mode, int* ncidp) {
  static auto* const function = resolve<decltype(nc_open)>("nc_open");
  return forward(function, path, mode, ncidp);
}

int nc_close(int ncid) {
  static auto* const function = resolve<decltype(nc_close)>("nc_close");
  return forward(function, ncid);
}

int nc_inq_varid(int ncid, const char* name, int* varidp) {
  static auto* const function = resolve<decltype(nc_inq_varid)>("nc_inq_varid");
  return forward(function, ncid, name, varidp);
}

int nc_inq_varndims(int ncid, int varid, int* ndimsp) {
  static auto* const function = resolve<decltype(nc_inq_varndims)>("nc_inq_varndims");
  return forward(function, ncid, varid, ndimsp);
}

int nc_inq_vardimid(int ncid, int varid, int* dimidsp) {
  static auto* const function = resolve<decltype(nc_inq_vardimid)>("nc_inq_vardimid");
  return forward(function, ncid, varid, dimidsp);
}

int nc_inq_dim(int ncid, int dimid, char* name, size_t* lenp) {
  static auto* const function = resolve<decltype(nc_inq_dim)>("nc_inq_dim");
  return forward(function, ncid, dimid, name, lenp);
}

int nc_get_var_double(int ncid, int varid, double* ip) {
  static auto* const function = resolve<decltype(nc_get_var_double)>("nc_get_var_double");
  return forward(function, ncid, varid, ip);
}

int nc_get_var_text(int ncid, int varid, char* ip) {
  static auto* const function = resolve<decltype(nc_get_var_text)>("nc_get_var_text");
  return forward(function, ncid, varid, ip);
}

const char* nc_strerror(int status) {
  const NetcdfLibrary& netcdf = library();
  if (netcdf.handle == nullptr) return netcdf.error.c_str();
  if (status == kLibraryMissing)
    return "a function is missing from the netCDF library " SHIPMOTION_NETCDF_LIBRARY;
  static decltype(nc_strerror)* const function = resolve<decltype(nc_strerror)>("nc_strerror");
  return function != nullptr ? function(status) : "nc_strerror is missing from the netCDF library";
}

}  // extern "C"
