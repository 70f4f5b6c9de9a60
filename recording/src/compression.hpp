#pragma once
// Chunk compression: zstd (one frame) and lz4 (the LZ4 frame format, as MCAP requires, not a
// raw LZ4 block). A Compressor keeps its context between chunks.

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tecs/recording/types.hpp"

namespace tecs::recording::detail {

class Compressor {
 public:
  Compressor(Compression c, int level);
  ~Compressor();
  Compressor(const Compressor&) = delete;
  Compressor& operator=(const Compressor&) = delete;
  //! Replaces `out` with `in` compressed (or copied for Compression::none).
  void compress(std::span<const std::byte> in, std::vector<std::byte>& out);
  Compression kind() const { return kind_; }

 private:
  Compression kind_;
  int level_;
  struct Contexts;
  std::unique_ptr<Contexts> ctx_;
};

//! Decompresses `in`, compressed as MCAP's `compression` names it ("", "zstd", "lz4"), into
//! `out`, which must come out exactly `size` bytes. The size is checked against what the
//! frame declares (or could hold) before anything is allocated, and against `max_size`, so a
//! corrupted size cannot make us allocate without bound. Returns "" on success, else what
//! went wrong.
std::string decompress(std::string_view compression, std::span<const std::byte> in, std::uint64_t size, std::uint64_t max_size,
                       std::vector<std::byte>& out);

}  // namespace tecs::recording::detail
