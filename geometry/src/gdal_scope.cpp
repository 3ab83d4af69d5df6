// SPDX-License-Identifier: MIT
#include "deroa/geometry/gdal_scope.hpp"

#include <cpl_error.h>
#include <gdal.h>

#include <mutex>

namespace deroa::geometry {

GdalScope::GdalScope() {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  CPLPushErrorHandler(CPLQuietErrorHandler);
  CPLErrorReset();
}

GdalScope::~GdalScope() { CPLPopErrorHandler(); }

std::string GdalScope::lastError() const {
  const char* msg = CPLGetLastErrorMsg();
  if (msg == nullptr || *msg == '\0') return "";
  return std::string("; GDAL: ") + msg;
}

}  // namespace deroa::geometry
