// SPDX-License-Identifier: MIT
#include "deroa/geometry/gdal_scope.hpp"

#include <mutex>

#include <cpl_error.h>
#include <gdal.h>

namespace deroa::geometry {

GdalScope::GdalScope() {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  CPLPushErrorHandler(CPLQuietErrorHandler);
  CPLErrorReset();
}

GdalScope::~GdalScope() {
  CPLPopErrorHandler();
}

std::string GdalScope::lastError() const {
  const char* msg = CPLGetLastErrorMsg();
  if (msg == nullptr || *msg == '\0') return "";
  return std::string("; GDAL: ") + msg;
}

std::string GdalScope::openFailure(const std::filesystem::path& path, unsigned open_flags,
                                   const std::string& what) const {
  const std::string gdal_message = lastError();
  const unsigned kinds = open_flags & (GDAL_OF_RASTER | GDAL_OF_VECTOR);
  const unsigned other = kinds == GDAL_OF_RASTER   ? GDAL_OF_VECTOR
                         : kinds == GDAL_OF_VECTOR ? GDAL_OF_RASTER
                                                   : 0;
  if (other != 0) {
    if (GDALDatasetH ds =
            GDALOpenEx(path.c_str(), other | GDAL_OF_READONLY, nullptr, nullptr, nullptr)) {
      const std::string driver = GDALGetDriverShortName(GDALGetDatasetDriver(ds));
      GDALClose(ds);
      return std::string("is a ") + (other == GDAL_OF_VECTOR ? "vector" : "raster") + " file (" +
             driver + "), expected a " + what;
    }
  }
  GDALDriverH driver =
      GDALIdentifyDriverEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_VECTOR, nullptr, nullptr);
  if (driver != nullptr && gdal_message.empty()) {
    return std::string("is a ") + GDALGetDriverLongName(driver) +
           " file with no layers, expected a " + what;
  }
  return "cannot open as a " + what + " (unreadable, corrupt or unsupported format)" + gdal_message;
}

}  // namespace deroa::geometry
