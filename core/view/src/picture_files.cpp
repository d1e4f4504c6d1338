// The view role's side of the media module (media_pictures.hpp).
#include "monocle/view/picture_files.hpp"

#include "media_pictures.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/base/media_module.hpp"

namespace monocle {
namespace view_detail {

const MediaPictures& media_pictures() {
  using PicturesFunction = const MediaPictures* (*)();
  static const MediaPictures* const pictures = [] {
    const auto get = reinterpret_cast<PicturesFunction>(media_module_symbol(kMediaPicturesSymbol));
    const MediaPictures* found = get();
    if (found == nullptr || found->mat_size != MediaPictures{}.mat_size) {
      throw InputError({Diagnostic{
          media_module_file(), {}, "monocle's media module is from another build: reinstall it"}});
    }
    return found;
  }();
  return *pictures;
}

}  // namespace view_detail

bool write_picture(const std::filesystem::path& file, const cv::Mat& image,
                   const std::vector<int>& parameters) {
  return view_detail::media_pictures().write_picture(file, image, parameters);
}

bool encode_picture(const std::string& extension, const cv::Mat& image,
                    std::vector<unsigned char>& bytes, const std::vector<int>& parameters) {
  return view_detail::media_pictures().encode_picture(extension, image, bytes, parameters);
}

}  // namespace monocle
