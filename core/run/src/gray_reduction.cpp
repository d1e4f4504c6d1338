#include "monocle/run/gray_reduction.hpp"

#include <monocle/sdk/small_gray.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>

namespace monocle {
namespace {

// OpenCV 4.6's area resize vectorises its whole-factor path only for a
// factor of 2; any other whole factor walks each block through a table of
// offsets, pixel by pixel (0.08-0.12 ms for 640x480 by 4, more than the
// small image's consumers spend on it). Here each band of kFactor rows is
// summed down the columns into 16-bit sums (at most 16 x 16 x 255 = 65280),
// then across each block, and rounded as OpenCV rounds sum / f^2: to
// nearest, ties to even (its saturate_cast of sum * (1 / f^2), which is exact
// for a power of two). tests/unit/test_gray_reduction.cpp compares the bytes
// with cv::resize's.
template <int kFactor>
void reduce_by_power_of_two(const cv::Mat& given, cv::Mat& out) {
  // A header of its own holds the pixels, so `out` may be `given` itself.
  const cv::Mat source = given;
  static_assert(kFactor >= 4 && kFactor <= 16 && std::has_single_bit(unsigned{kFactor}));
  constexpr int kShift = 2 * std::countr_zero(unsigned{kFactor});  // f^2 = 2^kShift
  constexpr unsigned kHalf = 1U << (kShift - 1);
  constexpr unsigned kRemainder = (1U << kShift) - 1U;
  // Columns per pass: a multiple of every factor, 2 KiB of sums on the
  // stack, so nothing is allocated whatever the frame's width.
  constexpr int kSpan = 1024;
  // Sixteen columns at a time: a count the compiler vectorises even at -O2,
  // whose cheap cost model takes no loop of unknown length.
  constexpr int kLanes = 16;
  std::array<uint16_t, kSpan> sums{};
  out.create(source.rows / kFactor, source.cols / kFactor, CV_8UC1);
  for (int out_row = 0; out_row < out.rows; ++out_row) {
    auto* const reduced = out.ptr<uint8_t>(out_row);
    for (int first = 0; first < source.cols; first += kSpan) {
      const int span = std::min(kSpan, source.cols - first);
      const uint8_t* const top = source.ptr<uint8_t>(out_row * kFactor) + first;
      std::copy(top, top + span, sums.begin());
      for (int row = 1; row < kFactor; ++row) {
        const uint8_t* const pixels = source.ptr<uint8_t>((out_row * kFactor) + row) + first;
        int x = 0;
        for (; x + kLanes <= span; x += kLanes) {
          for (int lane = 0; lane < kLanes; ++lane) {
            sums[x + lane] = static_cast<uint16_t>(sums[x + lane] + pixels[x + lane]);
          }
        }
        for (; x < span; ++x) sums[x] = static_cast<uint16_t>(sums[x] + pixels[x]);
      }
      for (int block = 0; block < span / kFactor; ++block) {
        unsigned sum = 0;
        for (int k = 0; k < kFactor; ++k) sum += sums[(block * kFactor) + k];
        const unsigned mean = sum >> kShift;
        const unsigned rest = sum & kRemainder;
        const bool up = rest > kHalf || (rest == kHalf && (mean & 1U) != 0);
        reduced[(first / kFactor) + block] = static_cast<uint8_t>(mean + (up ? 1U : 0U));
      }
    }
  }
}

}  // namespace

void reduce_gray_by(const cv::Mat& source, int factor, cv::Mat& out) {
  if (source.type() == CV_8UC1 && factor > 1 && source.cols % factor == 0 &&
      source.rows % factor == 0) {
    switch (factor) {
      case 4:
        reduce_by_power_of_two<4>(source, out);
        return;
      case 8:
        reduce_by_power_of_two<8>(source, out);
        return;
      case 16:
        reduce_by_power_of_two<16>(source, out);
        return;
      default:
        break;
    }
  }
  sdk::reduce_by(source, factor, out);
}

}  // namespace monocle
