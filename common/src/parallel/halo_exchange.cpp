#include "fsi/common/halo_exchange.hpp"

#include <cstddef>
#include <utility>

#include "fsi/common/error.hpp"

namespace fsi::common {
namespace {

constexpr int kHaloTag = 2;

std::size_t scaled(std::int32_t count, int block_size) {
  return static_cast<std::size_t>(count) * static_cast<std::size_t>(block_size);
}

/// Copy block_size values of each listed entry into consecutive positions of buffer.
void pack(std::span<const double> values, const std::vector<std::int32_t>& indices, int block_size,
          std::vector<double>& buffer) {
  buffer.resize(scaled(static_cast<std::int32_t>(indices.size()), block_size));
  double* out = buffer.data();
  for (const std::int32_t i : indices) {
    const double* in = values.data() + scaled(i, block_size);
    for (int j = 0; j < block_size; ++j) {
      *out++ = in[j];
    }
  }
}

}  // namespace

HaloExchange::HaloExchange(HaloPattern pattern) : pattern_(std::move(pattern)) {}

HaloExchange::HaloExchange(HaloExchange&& other) noexcept
    : pattern_(std::move(other.pattern_)),
      phase_(std::exchange(other.phase_, Phase::idle)),
      block_size_(other.block_size_),
      values_size_(other.values_size_),
      send_buffer_(std::move(other.send_buffer_)),
      recv_buffer_(std::move(other.recv_buffer_)),
      requests_(std::move(other.requests_)) {}

HaloExchange::~HaloExchange() {
  if (phase_ == Phase::idle) {
    return;
  }
  // Only reached while unwinding from an error between begin_* and end_*. Waiting could hang (the
  // neighbours may have stopped), freeing the buffers could let MPI write into freed memory: free
  // the requests (the transfers complete in the background) and leak the buffers.
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (finalized == 0) {
    for (MPI_Request& request : requests_) {
      if (request != MPI_REQUEST_NULL) {
        MPI_Request_free(&request);
      }
    }
  }
  static_cast<void>(new std::vector<double>(std::move(send_buffer_)));  // deliberate leak
  static_cast<void>(new std::vector<double>(std::move(recv_buffer_)));
}

void HaloExchange::post(const std::vector<int>& to_ranks,
                        const std::vector<std::int32_t>& to_offsets,
                        const std::vector<int>& from_ranks,
                        const std::vector<std::int32_t>& from_offsets) {
  recv_buffer_.resize(scaled(from_offsets.back(), block_size_));
  requests_.clear();
  for (std::size_t k = 0; k < from_ranks.size(); ++k) {
    requests_.emplace_back();
    MPI_Irecv(recv_buffer_.data() + scaled(from_offsets[k], block_size_),
              static_cast<int>(scaled(from_offsets[k + 1] - from_offsets[k], block_size_)),
              MPI_DOUBLE, from_ranks[k], kHaloTag, pattern_.comm, &requests_.back());
  }
  for (std::size_t k = 0; k < to_ranks.size(); ++k) {
    requests_.emplace_back();
    MPI_Isend(send_buffer_.data() + scaled(to_offsets[k], block_size_),
              static_cast<int>(scaled(to_offsets[k + 1] - to_offsets[k], block_size_)), MPI_DOUBLE,
              to_ranks[k], kHaloTag, pattern_.comm, &requests_.back());
  }
}

void HaloExchange::wait_all() {
  MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
  requests_.clear();
}

void HaloExchange::begin_forward(std::span<const double> values, int block_size) {
  FSI_ASSERT(phase_ == Phase::idle, "begin_forward while another exchange is in flight");
  FSI_ASSERT(block_size >= 1 && values.size() == scaled(pattern_.num_local(), block_size),
             "halo forward: " << values.size() << " values, expected " << pattern_.num_local()
                              << " entries x block size " << block_size);
  phase_ = Phase::forward;
  block_size_ = block_size;
  values_size_ = values.size();
  pack(values, pattern_.send_indices, block_size, send_buffer_);
  post(pattern_.send_ranks, pattern_.send_offsets, pattern_.recv_ranks, pattern_.recv_offsets);
}

void HaloExchange::end_forward(std::span<double> values) {
  FSI_ASSERT(phase_ == Phase::forward, "end_forward without begin_forward");
  FSI_ASSERT(values.size() == values_size_,
             "end_forward on " << values.size() << " values, begun on " << values_size_);
  wait_all();
  phase_ = Phase::idle;
  const double* in = recv_buffer_.data();
  for (const std::int32_t ghost : pattern_.recv_indices) {
    double* out = values.data() + scaled(ghost, block_size_);
    for (int j = 0; j < block_size_; ++j) {
      out[j] = *in++;
    }
  }
}

void HaloExchange::forward(std::span<double> values, int block_size) {
  begin_forward(values, block_size);
  end_forward(values);
}

void HaloExchange::begin_reverse_sum(std::span<const double> values, int block_size) {
  FSI_ASSERT(phase_ == Phase::idle, "begin_reverse_sum while another exchange is in flight");
  FSI_ASSERT(block_size >= 1 && values.size() == scaled(pattern_.num_local(), block_size),
             "halo reverse sum: " << values.size() << " values, expected " << pattern_.num_local()
                                  << " entries x block size " << block_size);
  phase_ = Phase::reverse;
  block_size_ = block_size;
  values_size_ = values.size();
  pack(values, pattern_.recv_indices, block_size, send_buffer_);
  post(pattern_.recv_ranks, pattern_.recv_offsets, pattern_.send_ranks, pattern_.send_offsets);
}

void HaloExchange::end_reverse_sum(std::span<double> values) {
  FSI_ASSERT(phase_ == Phase::reverse, "end_reverse_sum without begin_reverse_sum");
  FSI_ASSERT(values.size() == values_size_,
             "end_reverse_sum on " << values.size() << " values, begun on " << values_size_);
  wait_all();
  phase_ = Phase::idle;
  // recv_buffer_ is ordered by ascending source rank, so the additions happen in rank order.
  const double* in = recv_buffer_.data();
  for (const std::int32_t owned : pattern_.send_indices) {
    double* out = values.data() + scaled(owned, block_size_);
    for (int j = 0; j < block_size_; ++j) {
      out[j] += *in++;
    }
  }
}

void HaloExchange::reverse_sum(std::span<double> values, int block_size) {
  begin_reverse_sum(values, block_size);
  end_reverse_sum(values);
}

}  // namespace fsi::common
