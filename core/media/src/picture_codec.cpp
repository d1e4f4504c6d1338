// Picture files and bytes (view's picture_files.hpp).
#include "media_tables.hpp"

#include <opencv2/imgcodecs.hpp>

namespace monocle::media {

bool write_picture(const std::filesystem::path& file, const cv::Mat& image,
                   const std::vector<int>& parameters) {
  return cv::imwrite(file.string(), image, parameters);
}

bool encode_picture(const std::string& extension, const cv::Mat& image,
                    std::vector<unsigned char>& bytes, const std::vector<int>& parameters) {
  return cv::imencode(extension, image, bytes, parameters);
}

}  // namespace monocle::media
