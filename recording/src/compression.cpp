#include "compression.hpp"

#include <lz4frame.h>
#include <zstd.h>

#include <cstring>

#include "tecs/recording/types.hpp"

namespace tecs::recording::detail {

struct Compressor::Contexts {
  ZSTD_CCtx* zstd = nullptr;
  ~Contexts() { ZSTD_freeCCtx(zstd); }
};

Compressor::Compressor(Compression c, int level) : kind_(c), level_(level), ctx_(std::make_unique<Contexts>()) {
  if (kind_ == Compression::zstd) {
    ctx_->zstd = ZSTD_createCCtx();
    if (ctx_->zstd == nullptr) throw RecordingError("zstd: cannot create a compression context");
    if (level_ == 0) level_ = ZSTD_CLEVEL_DEFAULT;
  }
}

Compressor::~Compressor() = default;

void Compressor::compress(std::span<const std::byte> in, std::vector<std::byte>& out) {
  switch (kind_) {
    case Compression::none:
      out.assign(in.begin(), in.end());
      return;
    case Compression::zstd: {
      out.resize(ZSTD_compressBound(in.size()));
      const std::size_t n = ZSTD_compressCCtx(ctx_->zstd, out.data(), out.size(), in.data(), in.size(), level_);
      if (ZSTD_isError(n)) throw RecordingError(std::string("zstd: ") + ZSTD_getErrorName(n));
      out.resize(n);
      return;
    }
    case Compression::lz4: {
      LZ4F_preferences_t prefs;
      std::memset(&prefs, 0, sizeof prefs);
      prefs.frameInfo.contentSize = in.size();
      prefs.compressionLevel = level_;
      out.resize(LZ4F_compressFrameBound(in.size(), &prefs));
      const std::size_t n = LZ4F_compressFrame(out.data(), out.size(), in.data(), in.size(), &prefs);
      if (LZ4F_isError(n)) throw RecordingError(std::string("lz4: ") + LZ4F_getErrorName(n));
      out.resize(n);
      return;
    }
  }
}

namespace {

std::string size_mismatch(const char* what, std::uint64_t declared, std::uint64_t size) {
  return std::string(what) + " holds " + std::to_string(declared) + " bytes, the chunk says " + std::to_string(size);
}

//! What is wrong with `size` for this compressed input, before decompressing it.
std::string check_size(std::string_view compression, std::span<const std::byte> in, std::uint64_t size) {
  if (compression.empty()) return in.size() == size ? std::string() : size_mismatch("uncompressed chunk", in.size(), size);
  if (compression == "zstd") {
    const unsigned long long declared = ZSTD_getFrameContentSize(in.data(), in.size());
    if (declared == ZSTD_CONTENTSIZE_ERROR) return "not a zstd frame";
    if (declared != ZSTD_CONTENTSIZE_UNKNOWN && declared != size) return size_mismatch("zstd frame", declared, size);
    // zstd cannot expand data more than 32,768 times: its densest block, a run, is 4 bytes
    // (3 of header, 1 of data) for at most ZSTD_BLOCKSIZE_MAX (128 KiB).
    if (declared == ZSTD_CONTENTSIZE_UNKNOWN && size > (ZSTD_BLOCKSIZE_MAX / 4) * static_cast<std::uint64_t>(in.size())) {
      return "zstd frame of " + std::to_string(in.size()) + " bytes cannot hold the " + std::to_string(size) + " bytes the chunk says";
    }
    return {};
  }
  if (compression == "lz4") {
    LZ4F_dctx* dctx = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&dctx, LZ4F_VERSION))) return "lz4: cannot create a context";
    LZ4F_frameInfo_t info;
    std::memset(&info, 0, sizeof info);
    std::size_t n = in.size();
    const std::size_t r = LZ4F_getFrameInfo(dctx, &info, in.data(), &n);
    LZ4F_freeDecompressionContext(dctx);
    if (LZ4F_isError(r)) return std::string("lz4 frame header: ") + LZ4F_getErrorName(r);
    if (info.contentSize != 0 && info.contentSize != size) return size_mismatch("lz4 frame", info.contentSize, size);
    // LZ4 cannot expand data more than 255 times.
    if (info.contentSize == 0 && size > 255 * static_cast<std::uint64_t>(in.size()) + 64) {
      return "lz4 frame of " + std::to_string(in.size()) + " bytes cannot hold the " + std::to_string(size) + " bytes the chunk says";
    }
    return {};
  }
  return "unsupported compression \"" + std::string(compression) + "\" (expected \"\", \"zstd\" or \"lz4\")";
}

std::string zstd_decompress(std::span<const std::byte> in, std::span<std::byte> out) {
  const std::size_t n = ZSTD_decompress(out.data(), out.size(), in.data(), in.size());
  if (ZSTD_isError(n)) return std::string("zstd: ") + ZSTD_getErrorName(n);
  if (n != out.size()) return size_mismatch("zstd frame", n, out.size());
  return {};
}
std::string lz4_decompress(std::span<const std::byte> in, std::span<std::byte> out) {
  LZ4F_dctx* dctx = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&dctx, LZ4F_VERSION))) return "lz4: cannot create a context";
  std::size_t in_pos = 0;
  std::size_t out_pos = 0;
  std::string err;
  while (true) {
    std::size_t in_n = in.size() - in_pos;
    std::size_t out_n = out.size() - out_pos;
    const std::size_t hint = LZ4F_decompress(dctx, out.data() + out_pos, &out_n, in.data() + in_pos, &in_n, nullptr);
    if (LZ4F_isError(hint)) {
      err = std::string("lz4: ") + LZ4F_getErrorName(hint);
      break;
    }
    in_pos += in_n;
    out_pos += out_n;
    if (hint == 0) break;  // frame complete
    if (in_n == 0 && out_n == 0) {
      err = in_pos == in.size() ? "lz4 frame ends early" : "lz4 frame holds more than the chunk says";
      break;
    }
  }
  LZ4F_freeDecompressionContext(dctx);
  if (!err.empty()) return err;
  if (out_pos != out.size()) {
    return "lz4 gave " + std::to_string(out_pos) + " bytes, the chunk says " + std::to_string(out.size());
  }
  if (in_pos != in.size()) return "lz4 frame ends " + std::to_string(in.size() - in_pos) + " bytes before the chunk's data";
  return {};
}

}  // namespace

std::string decompress(std::string_view compression, std::span<const std::byte> in, std::uint64_t size, std::uint64_t max_size,
                       std::vector<std::byte>& out) {
  if (size > max_size) {
    return "chunk declares " + std::to_string(size) + " uncompressed bytes, more than the reader's limit of " + std::to_string(max_size);
  }
  if (std::string err = check_size(compression, in, size); !err.empty()) return err;
  out.resize(static_cast<std::size_t>(size));
  if (compression.empty()) {
    if (!in.empty()) std::memcpy(out.data(), in.data(), in.size());
    return {};
  }
  return compression == "zstd" ? zstd_decompress(in, out) : lz4_decompress(in, out);
}

}  // namespace tecs::recording::detail
