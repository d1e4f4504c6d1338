// Which files of a folder are frames, and in what order.
#include "source_detail.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <system_error>

namespace monocle::detail {
namespace {

// Extensions OpenCV 4.6's imgcodecs reads on Debian (lower case, with dot).
constexpr std::array<std::string_view, 17> image_extensions = {
    ".png", ".jpg", ".jpeg", ".jpe", ".bmp", ".dib", ".tif", ".tiff", ".webp",
    ".pgm", ".ppm", ".pbm",  ".pnm", ".pxm", ".jp2", ".exr", ".hdr"};

bool is_digit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

bool has_image_extension(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return std::find(image_extensions.begin(), image_extensions.end(), extension) !=
         image_extensions.end();
}

// Compares two runs of digits by value without converting (runs may be
// longer than any integer type): fewer significant digits is smaller.
int compare_numbers(std::string_view a, std::string_view b) {
  const auto significant = [](std::string_view digits) {
    const size_t first = digits.find_first_not_of('0');
    return first == std::string_view::npos ? std::string_view{} : digits.substr(first);
  };
  const std::string_view sa = significant(a);
  const std::string_view sb = significant(b);
  if (sa.size() != sb.size()) return sa.size() < sb.size() ? -1 : 1;
  return sa.compare(sb);
}

std::string_view digit_run(std::string_view text, size_t from) {
  size_t end = from;
  while (end < text.size() && is_digit(text[end])) ++end;
  return text.substr(from, end - from);
}

}  // namespace

bool natural_less(std::string_view a, std::string_view b) {
  size_t i = 0;
  size_t j = 0;
  while (i < a.size() && j < b.size()) {
    if (is_digit(a[i]) && is_digit(b[j])) {
      const std::string_view run_a = digit_run(a, i);
      const std::string_view run_b = digit_run(b, j);
      if (const int order = compare_numbers(run_a, run_b); order != 0) return order < 0;
      i += run_a.size();
      j += run_b.size();
    } else {
      if (a[i] != b[j]) return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
      ++i;
      ++j;
    }
  }
  if ((a.size() - i) != (b.size() - j)) return (a.size() - i) < (b.size() - j);
  return a < b;  // equal by value ("01" vs "1"): any fixed order will do
}

std::vector<std::filesystem::path> list_images(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> images;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    // Hidden files include the "._0001.png" resource forks macOS leaves behind.
    if (name.empty() || name.front() == '.') continue;
    if (!entry.is_regular_file(ec) || !has_image_extension(entry.path())) continue;
    images.push_back(entry.path());
  }
  std::sort(images.begin(), images.end(), [](const auto& a, const auto& b) {
    return natural_less(a.filename().string(), b.filename().string());
  });
  return images;
}

}  // namespace monocle::detail
