#include "splintr/bytes.h"

#include <array>
#include <cmath>
#include <cstring>

#include <opencv2/core.hpp>
#include <zlib.h>

namespace splintr {
namespace {
// Limits that keep a corrupt header from asking for absurd allocations.
constexpr uint64_t kMaxString = 1u << 26;   // 64 MiB
constexpr int kMaxDim = 1 << 20;
}  // namespace

// Little-endian whatever the host, a whole number at a time.
void ByteWriter::U32(uint32_t v) {
  char b[4];
  for (int i = 0; i < 4; ++i) b[i] = static_cast<char>(static_cast<uint8_t>(v >> (8 * i)));
  buf_.append(b, 4);
}
void ByteWriter::U64(uint64_t v) {
  char b[8];
  for (int i = 0; i < 8; ++i) b[i] = static_cast<char>(static_cast<uint8_t>(v >> (8 * i)));
  buf_.append(b, 8);
}
void ByteWriter::F32(float v) {
  uint32_t u;
  std::memcpy(&u, &v, 4);
  U32(u);
}
void ByteWriter::F64(double v) {
  uint64_t u;
  std::memcpy(&u, &v, 8);
  U64(u);
}
void ByteWriter::Str(std::string_view s) {
  U64(s.size());
  buf_.append(s);
}
void ByteWriter::Mat(const cv::Mat& m) {
  CV_Assert(m.dims <= 2);
  const cv::Mat c = m.isContinuous() ? m : m.clone();
  I32(c.rows);
  I32(c.cols);
  I32(c.type());
  const size_t n = c.total() * c.elemSize();
  U64(n);
  if (n) buf_.append(reinterpret_cast<const char*>(c.data), n);
}

void ByteReader::Need(size_t n) const {
  if (n > data_.size() - pos_) throw FormatError("truncated record");
}
uint8_t ByteReader::U8() {
  Need(1);
  return static_cast<uint8_t>(data_[pos_++]);
}
uint32_t ByteReader::U32() {
  Need(4);
  const auto* b = reinterpret_cast<const unsigned char*>(data_.data() + pos_);
  pos_ += 4;
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(b[i]) << (8 * i);
  return v;
}
uint64_t ByteReader::U64() {
  Need(8);
  const auto* b = reinterpret_cast<const unsigned char*>(data_.data() + pos_);
  pos_ += 8;
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(b[i]) << (8 * i);
  return v;
}
float ByteReader::F32() {
  const uint32_t u = U32();
  float v;
  std::memcpy(&v, &u, 4);
  return v;
}
double ByteReader::F64() {
  const uint64_t u = U64();
  double v;
  std::memcpy(&v, &u, 8);
  return v;
}
std::string ByteReader::Str() { return std::string(StrView()); }
std::string_view ByteReader::StrView() {
  const uint64_t n = U64();
  if (n > kMaxString) throw FormatError("string length out of range");
  return Raw(static_cast<size_t>(n));
}
std::string_view ByteReader::Raw(size_t n) {
  Need(n);
  std::string_view v = data_.substr(pos_, n);
  pos_ += n;
  return v;
}
float ByteReader::FiniteF32() {
  const float v = F32();
  if (!std::isfinite(v)) throw FormatError("non-finite number");
  return v;
}
cv::Mat ByteReader::Mat() {
  const int rows = I32(), cols = I32(), type = I32();
  const uint64_t n = U64();
  if (rows < 0 || cols < 0 || rows > kMaxDim || cols > kMaxDim) throw FormatError("matrix size out of range");
  if (CV_MAT_DEPTH(type) > CV_16F || type < 0 || type > CV_MAKETYPE(CV_16F, 4)) {
    throw FormatError("matrix type out of range");
  }
  // The header's size against the payload before anything is allocated (rows and cols are at
  // most 2^20 and an element at most 32 bytes: the product fits 64 bits).
  const uint64_t expected = rows && cols ? static_cast<uint64_t>(rows) * static_cast<uint64_t>(cols) *
                                               static_cast<uint64_t>(CV_ELEM_SIZE(type))
                                         : 0;
  if (n != expected) throw FormatError("matrix payload size mismatch");
  if (n > remaining()) throw FormatError("truncated record");
  cv::Mat m;
  if (rows && cols) m.create(rows, cols, type);
  if (n) std::memcpy(m.data, Raw(static_cast<size_t>(n)).data(), n);
  // Every matrix of a fingerprint is a histogram or a descriptor: a NaN or an infinity in one
  // would compare as anything (a NaN histogram scored 1.0, a MATCH).
  const int depth = CV_MAT_DEPTH(type);
  if ((depth == CV_32F || depth == CV_64F) && !m.empty() && !cv::checkRange(m.reshape(1))) {
    throw FormatError("matrix holds a non-finite value");
  }
  if (depth == CV_16F && !m.empty()) {
    cv::Mat f;
    m.convertTo(f, CV_32F);
    if (!cv::checkRange(f.reshape(1))) throw FormatError("matrix holds a non-finite value");
  }
  return m;
}

uint32_t Crc32(std::string_view bytes) {
  // zlib's CRC-32 (the same polynomial, reflection and final XOR as the table-driven loop this
  // replaced, several bytes a step instead of one): stored checksums read as before.
  return static_cast<uint32_t>(
      crc32_z(crc32_z(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(bytes.data()), bytes.size()));
}

}  // namespace splintr
