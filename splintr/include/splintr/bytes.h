// Little-endian binary writer/reader for the versioned fingerprint format. The reader
// never reads past its buffer: a truncated or corrupt record throws FormatError.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace cv { class Mat; }

namespace splintr {

// A malformed byte record; callers turn it into an common::InputError naming the file.
class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ByteWriter {
 public:
  void U8(uint8_t v) { buf_.push_back(static_cast<char>(v)); }
  void U32(uint32_t v);
  void U64(uint64_t v);
  void I32(int32_t v) { U32(static_cast<uint32_t>(v)); }
  void F32(float v);
  void F64(double v);
  void Str(std::string_view s);
  // A 2-D matrix of any depth and channel count (continuous copy).
  void Mat(const cv::Mat& m);
  void Raw(std::string_view bytes) { buf_.append(bytes); }
  const std::string& bytes() const { return buf_; }

 private:
  std::string buf_;
};

class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : data_(bytes) {}
  uint8_t U8();
  uint32_t U32();
  uint64_t U64();
  int32_t I32() { return static_cast<int32_t>(U32()); }
  float F32();
  float FiniteF32();  // F32, throwing FormatError on NaN or an infinity
  double F64();
  std::string Str();
  // Str without the copy: a view into the bytes being read (valid as long as they are).
  std::string_view StrView();
  // A matrix; its header is checked against the payload before allocating, and a float
  // matrix must hold finite values only.
  cv::Mat Mat();
  std::string_view Raw(size_t n);
  size_t remaining() const { return data_.size() - pos_; }
  bool done() const { return pos_ == data_.size(); }

 private:
  void Need(size_t n) const;
  std::string_view data_;
  size_t pos_ = 0;
};

// CRC-32 (IEEE 802.3 polynomial), for detecting corrupt files.
uint32_t Crc32(std::string_view bytes);

}  // namespace splintr
