#include "topopt/output/density_image.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "core/atomic_file.hpp"
#include "core/input_error.hpp"

namespace blue::topopt {

namespace {

const std::array<std::uint32_t, 256>& crc_table() {
  static const std::array<std::uint32_t, 256> t = [] {
    std::array<std::uint32_t, 256> a{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      a[n] = c;
    }
    return a;
  }();
  return t;
}

void put32(std::string& s, std::uint32_t v) {
  for (int i = 3; i >= 0; --i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}

void chunk(std::string& out, const char* type, const std::string& data) {
  put32(out, static_cast<std::uint32_t>(data.size()));
  std::string td(type, 4);
  td += data;
  out += td;
  put32(out, crc32(reinterpret_cast<const std::uint8_t*>(td.data()), td.size()));
}

}  // namespace

std::uint32_t crc32(const std::uint8_t* d, std::size_t n, std::uint32_t crc) {
  const auto& t = crc_table();
  std::uint32_t c = crc ^ 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) c = t[(c ^ d[i]) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

std::string encode_png_gray(int w, int h, const std::vector<std::uint8_t>& px) {
  if (w <= 0 || h <= 0) throw InputError("PNG image: size must be positive");
  if (px.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h))
    throw InputError("PNG image: pixel count does not match width x height");
  // Raw scanlines: filter byte 0 then the row.
  std::string raw;
  raw.reserve(static_cast<std::size_t>(h) * (w + 1));
  for (int y = 0; y < h; ++y) {
    raw.push_back('\0');
    raw.append(reinterpret_cast<const char*>(px.data()) + static_cast<std::size_t>(y) * w, static_cast<std::size_t>(w));
  }
  // zlib stream (RFC 1950): header 0x78 0x01, stored deflate blocks (RFC 1951), Adler-32.
  std::string z;
  z.push_back(static_cast<char>(0x78));
  z.push_back(static_cast<char>(0x01));
  std::size_t pos = 0;
  do {
    const std::size_t len = std::min<std::size_t>(65535, raw.size() - pos);
    const bool last = pos + len == raw.size();
    z.push_back(static_cast<char>(last ? 1 : 0));
    z.push_back(static_cast<char>(len & 0xFF));
    z.push_back(static_cast<char>((len >> 8) & 0xFF));
    z.push_back(static_cast<char>(~len & 0xFF));
    z.push_back(static_cast<char>((~len >> 8) & 0xFF));
    z.append(raw, pos, len);
    pos += len;
  } while (pos < raw.size());
  std::uint32_t a = 1, b = 0;
  for (unsigned char c : raw) {
    a = (a + c) % 65521u;
    b = (b + a) % 65521u;
  }
  put32(z, (b << 16) | a);
  // PNG: signature, IHDR (8-bit greyscale), IDAT, IEND.
  std::string out("\x89PNG\r\n\x1a\n", 8);
  std::string ihdr;
  put32(ihdr, static_cast<std::uint32_t>(w));
  put32(ihdr, static_cast<std::uint32_t>(h));
  ihdr += std::string("\x08\x00\x00\x00\x00", 5);  // bit depth 8, colour type 0, deflate, filter 0, no interlace
  chunk(out, "IHDR", ihdr);
  chunk(out, "IDAT", z);
  chunk(out, "IEND", "");
  return out;
}

void write_density_png(const std::filesystem::path& path, const Grid& g, const Eigen::VectorXd& x, int scale) {
  if (scale <= 0) scale = std::max(1, 800 / std::max(g.nelx, g.nely));
  const int W = g.nelx * scale, H = g.nely * scale;
  const int nz = g.is3d() ? g.nelz : 1;
  std::vector<std::uint8_t> px(static_cast<std::size_t>(W) * H);
  for (int j = 0; j < g.nely; ++j)
    for (int i = 0; i < g.nelx; ++i) {
      double s = 0;
      for (int k = 0; k < nz; ++k) s += x[g.element(i, j, k)];
      const double rho = std::clamp(s / nz, 0.0, 1.0);
      const auto v = static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - rho)));
      for (int dy = 0; dy < scale; ++dy)
        for (int dx = 0; dx < scale; ++dx)
          px[static_cast<std::size_t>((g.nely - 1 - j) * scale + dy) * W + static_cast<std::size_t>(i * scale + dx)] = v;
    }
  const std::string png = encode_png_gray(W, H, px);
  write_text_atomically(path, png);
}

void write_density_csv(const std::filesystem::path& path, const Grid& g, const Eigen::VectorXd& x) {
  write_file_atomically(path, [&](std::ostream& o) {
    o << (g.is3d() ? "x_mm,y_mm,z_mm,density\n" : "x_mm,y_mm,density\n");
    char line[128];
    for (Eigen::Index e = 0; e < x.size(); ++e) {
      const Eigen::Vector3d c = g.element_centre(e) * 1e3;
      if (g.is3d()) std::snprintf(line, sizeof line, "%.6g,%.6g,%.6g,%.6g\n", c.x(), c.y(), c.z(), x[e]);
      else std::snprintf(line, sizeof line, "%.6g,%.6g,%.6g\n", c.x(), c.y(), x[e]);
      o << line;
    }
  });
}

}  // namespace blue::topopt
