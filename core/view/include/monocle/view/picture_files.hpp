// Pictures as files and as bytes: cv::imwrite and cv::imencode, run by the
// media module (base/media_module.hpp) so that only the commands that write
// pictures load OpenCV's imgcodecs. The parameters are imgcodecs' own
// (cv::IMWRITE_JPEG_QUALITY, ...), whose header may be included for them.
#ifndef MONOCLE_VIEW_PICTURE_FILES_HPP
#define MONOCLE_VIEW_PICTURE_FILES_HPP

#include <opencv2/core.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace monocle {

// Writes `image` to `file` in the format its extension names; false when it
// cannot. Throws InputError when the media module cannot be loaded.
bool write_picture(const std::filesystem::path& file, const cv::Mat& image,
                   const std::vector<int>& parameters = {});

// Encodes `image` in the format `extension` (".jpg") names into `bytes`;
// false when it cannot. Throws InputError when the media module cannot be loaded.
bool encode_picture(const std::string& extension, const cv::Mat& image,
                    std::vector<unsigned char>& bytes, const std::vector<int>& parameters = {});

}  // namespace monocle

#endif
