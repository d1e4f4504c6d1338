// The media module's implementations of the view role's media functions
// (media_pictures.hpp), gathered into its tables by module.cpp.
#ifndef MONOCLE_MEDIA_SRC_MEDIA_TABLES_HPP
#define MONOCLE_MEDIA_SRC_MEDIA_TABLES_HPP

#include "media_pictures.hpp"

namespace monocle::media {

std::unique_ptr<view_detail::VideoFileWriter> make_video_writer();
std::optional<double> video_frames(const std::filesystem::path& file);
bool write_picture(const std::filesystem::path& file, const cv::Mat& image,
                   const std::vector<int>& parameters);
bool encode_picture(const std::string& extension, const cv::Mat& image,
                    std::vector<unsigned char>& bytes, const std::vector<int>& parameters);

}  // namespace monocle::media

#endif
