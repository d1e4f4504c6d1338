// libmonocle_media.so's entry points: one table per host role that uses it
// (base/media_module.hpp). They are the only symbols the module exports.
#include "media_sources.hpp"
#include "media_tables.hpp"
#include "source_detail.hpp"

#define MONOCLE_MEDIA_EXPORT __attribute__((visibility("default")))

extern "C" MONOCLE_MEDIA_EXPORT const monocle::detail::MediaSources* monocle_media_sources() {
  static const monocle::detail::MediaSources sources{
      sizeof(monocle::SourceOptions), sizeof(monocle::CapturedFrame),
      &monocle::detail::open_video_file, &monocle::detail::open_image_folder,
      &monocle::detail::open_live_source};
  return &sources;
}

extern "C" MONOCLE_MEDIA_EXPORT const monocle::view_detail::MediaPictures*
monocle_media_pictures() {
  static const monocle::view_detail::MediaPictures pictures{
      sizeof(cv::Mat), &monocle::media::make_video_writer, &monocle::media::video_frames,
      &monocle::media::write_picture, &monocle::media::encode_picture};
  return &pictures;
}
