#include "cellfly/core/io/opencellid_csv.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <zlib.h>

#include "cellfly/core/geodetic/geodetic_projection.hpp"

namespace cellfly::core {

std::string opencellid_csv(const Scenario& planar, const OpenCellidCsvOptions& o) {
  const GeodeticProjection projection(o.origin);
  std::string out;
  out.reserve(planar.stations.size() * o.sectors * 72 + 100);
  if (o.header) out += "radio,mcc,net,area,cell,unit,lon,lat,range,samples,changeable,created,updated,averageSignal\n";
  char row[160];
  for (std::size_t i = 0; i < planar.stations.size(); ++i) {
    const Station& s = planar.stations[i];
    const Vec2 p = projection.to_lonlat(s.position);
    for (std::uint32_t k = 0; k < o.sectors; ++k) {
      const unsigned long long cell = static_cast<unsigned long long>(i) * o.sectors + k;
      const int n = std::snprintf(row, sizeof row, "LTE,%u,%u,1,%llu,0,%.6f,%.6f,%.0f,10,1,1500000000,1700000000,0\n",
                                  o.mcc, o.net, cell, p.x(), p.y(), std::round(s.radius));
      out.append(row, static_cast<std::size_t>(n));
    }
  }
  return out;
}

std::string gzip_compress(const std::string& text) {
  z_stream z{};
  // windowBits 15 + 16: a gzip header and trailer rather than zlib's.
  if (deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    throw std::runtime_error("zlib: deflateInit2 failed");
  }
  std::string out(deflateBound(&z, static_cast<uLong>(text.size())), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = static_cast<uInt>(text.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int result = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  if (result != Z_STREAM_END) throw std::runtime_error("zlib: deflate did not finish");
  return out;
}

}  // namespace cellfly::core
