#include "gstreamer_pipeline.hpp"

#include "monocle/base/diagnostics.hpp"

#include <gst/app/gstappsink.h>
#include <gst/gst.h>
#include <gst/video/video.h>

#include <array>
#include <mutex>
#include <optional>

namespace monocle::detail {
namespace {

// How long one wait for a buffer lasts before the bus is looked at again: an
// element may fail without the end of stream that usually follows.
constexpr GstClockTime kPullSlice = 200 * GST_MSECOND;
// How long starting may take before it counts as failed (a camera that
// never answers, a network source that never connects).
constexpr GstClockTime kStartTimeout = 20 * GST_SECOND;

struct ObjectUnref {
  void operator()(gpointer object) const noexcept { gst_object_unref(object); }
};
struct SampleUnref {
  void operator()(GstSample* sample) const noexcept { gst_sample_unref(sample); }
};
struct MessageUnref {
  void operator()(GstMessage* message) const noexcept { gst_message_unref(message); }
};
struct ErrorFree {
  void operator()(GError* error) const noexcept { g_error_free(error); }
};
struct TextFree {
  void operator()(gchar* text) const noexcept { g_free(text); }
};

using ElementPtr = std::unique_ptr<GstElement, ObjectUnref>;
using BusPtr = std::unique_ptr<GstBus, ObjectUnref>;
using PadPtr = std::unique_ptr<GstPad, ObjectUnref>;
using SamplePtr = std::unique_ptr<GstSample, SampleUnref>;
using MessagePtr = std::unique_ptr<GstMessage, MessageUnref>;
using ErrorPtr = std::unique_ptr<GError, ErrorFree>;
using TextPtr = std::unique_ptr<gchar, TextFree>;

[[noreturn]] void fail(const std::string& description, std::string message) {
  throw InputError({Diagnostic{description, {}, std::move(message)}});
}

void initialise_once(const std::string& description) {
  static std::once_flag once;
  static std::string failure;
  std::call_once(once, [] {
    GError* raw = nullptr;
    if (gst_init_check(nullptr, nullptr, &raw) == FALSE) {
      const ErrorPtr error(raw);
      failure = error ? error->message : "gst_init failed";
    }
  });
  if (!failure.empty()) fail(description, "GStreamer does not start: " + failure);
}

// "element 'identity0': Failed after iterations as requested. (gstidentity.c(...): ...)"
std::string describe_error(GstMessage* message) {
  GError* raw = nullptr;
  gchar* raw_debug = nullptr;
  gst_message_parse_error(message, &raw, &raw_debug);
  const ErrorPtr error(raw);
  const TextPtr debug(raw_debug);
  std::string text = "element '";
  text += GST_MESSAGE_SRC_NAME(message) != nullptr ? GST_MESSAGE_SRC_NAME(message) : "?";
  text += "': ";
  text += error ? error->message : "unknown error";
  if (debug) {
    text += " (";
    text += debug.get();
    text += ')';
  }
  return text;
}

// The first error waiting on the bus, if there is one.
std::optional<std::string> pending_error(GstBus* bus) {
  const MessagePtr message(gst_bus_pop_filtered(bus, GST_MESSAGE_ERROR));
  if (!message) return std::nullopt;
  return describe_error(message.get());
}

ElementPtr find_appsink(GstElement* pipeline) {
  if (GST_IS_APP_SINK(pipeline)) return ElementPtr(GST_ELEMENT(gst_object_ref(pipeline)));
  if (!GST_IS_BIN(pipeline)) return nullptr;
  GstIterator* iterator = gst_bin_iterate_sinks(GST_BIN(pipeline));
  GValue item = G_VALUE_INIT;
  ElementPtr found;
  while (!found && gst_iterator_next(iterator, &item) == GST_ITERATOR_OK) {
    auto* element = GST_ELEMENT(g_value_get_object(&item));
    if (GST_IS_APP_SINK(element)) found.reset(GST_ELEMENT(gst_object_ref(element)));
    g_value_reset(&item);
  }
  g_value_unset(&item);
  gst_iterator_free(iterator);
  return found;
}

// The buffers that reached appsink, counted and timed on its sink pad by
// GStreamer's streaming thread, so a pulled buffer's arrival time and number
// are known and the ones appsink dropped in between can be counted.
class Arrivals {
 public:
  using Clock = std::chrono::steady_clock;

  void note(const GstBuffer* buffer) {
    const Clock::time_point now = Clock::now();
    const std::lock_guard lock(mutex_);
    recent_[count_ % recent_.size()] = Entry{buffer, now, count_};
    ++count_;
  }

  // The latest arrival of `buffer` (buffers are recycled by pools, so the
  // same address may have come before), if it is among the recent ones.
  std::optional<GstreamerPipeline::Arrival> find(const GstBuffer* buffer) const {
    const std::lock_guard lock(mutex_);
    const uint64_t kept = std::min<uint64_t>(count_, recent_.size());
    for (uint64_t back = 1; back <= kept; ++back) {
      const Entry& entry = recent_[(count_ - back) % recent_.size()];
      if (entry.buffer == buffer) return GstreamerPipeline::Arrival{entry.at, entry.sequence};
    }
    return std::nullopt;
  }

 private:
  struct Entry {
    const GstBuffer* buffer = nullptr;
    Clock::time_point at;
    uint64_t sequence = 0;
  };
  mutable std::mutex mutex_;
  // appsink holds at most one buffer and syncs one more: a few suffice.
  std::array<Entry, 8> recent_{};
  uint64_t count_ = 0;
};

GstPadProbeReturn note_arrival(GstPad* /*pad*/, GstPadProbeInfo* info, gpointer arrivals) {
  static_cast<Arrivals*>(arrivals)->note(GST_PAD_PROBE_INFO_BUFFER(info));
  return GST_PAD_PROBE_OK;
}

// Whether what feeds appsink is live, by the latency query upstream of it
// (appsink itself answers live whenever it syncs to the clock).
bool is_live_upstream(GstElement* sink) {
  const PadPtr pad(gst_element_get_static_pad(sink, "sink"));
  if (!pad) return false;
  GstQuery* query = gst_query_new_latency();
  gboolean live = FALSE;
  if (gst_pad_peer_query(pad.get(), query) != FALSE) {
    gst_query_parse_latency(query, &live, nullptr, nullptr);
  }
  gst_query_unref(query);
  return live != FALSE;
}

}  // namespace

struct GstreamerPipeline::Handles {
  // Before the elements: the probe that writes it is gone once the pipeline
  // is stopped (the destructor) and released.
  Arrivals arrivals;
  ElementPtr pipeline;
  ElementPtr sink;
  BusPtr bus;
};

GstreamerPipeline::GstreamerPipeline(const std::string& description, const std::atomic<bool>* stop,
                                     bool latest_wins)
    : handles_(std::make_unique<Handles>()), stop_(stop) {
  initialise_once(description);
  GError* raw = nullptr;
  handles_->pipeline.reset(gst_parse_launch(description.c_str(), &raw));
  const ErrorPtr error(raw);
  if (error || !handles_->pipeline) {
    fail(description, std::string("the pipeline does not parse: ") +
                          (error ? error->message : "unknown error") +
                          "; check the element names and that the GStreamer plugins providing "
                          "them are installed (gst-inspect-1.0 NAME)");
  }
  handles_->sink = find_appsink(handles_->pipeline.get());
  if (!handles_->sink) {
    fail(description, "the pipeline has no appsink; end it in `! videoconvert ! appsink`");
  }
  auto* sink = GST_APP_SINK(handles_->sink.get());
  // The two layouts CapturedFrame carries; videoconvert before appsink makes them.
  GstCaps* caps = gst_caps_from_string("video/x-raw, format=(string){BGR, GRAY8}");
  gst_app_sink_set_caps(sink, caps);
  gst_caps_unref(caps);
  // One buffer in hand, as OpenCV's backend keeps: a slow run holds the
  // pipeline back (files), or the next buffer replaces it (latest wins).
  gst_app_sink_set_max_buffers(sink, 1);
  gst_app_sink_set_drop(sink, latest_wins ? TRUE : FALSE);
  drops_ = latest_wins;
  if (const PadPtr pad(gst_element_get_static_pad(handles_->sink.get(), "sink")); pad) {
    gst_pad_add_probe(pad.get(), GST_PAD_PROBE_TYPE_BUFFER, note_arrival, &handles_->arrivals,
                      nullptr);
  }
  handles_->bus.reset(gst_element_get_bus(handles_->pipeline.get()));

  const auto started = gst_element_set_state(handles_->pipeline.get(), GST_STATE_PLAYING);
  const auto settled =
      started == GST_STATE_CHANGE_FAILURE
          ? started
          : gst_element_get_state(handles_->pipeline.get(), nullptr, nullptr, kStartTimeout);
  if (settled == GST_STATE_CHANGE_FAILURE || settled == GST_STATE_CHANGE_ASYNC) {
    const std::optional<std::string> why = pending_error(handles_->bus.get());
    gst_element_set_state(handles_->pipeline.get(), GST_STATE_NULL);
    fail(description,
         "cannot start the GStreamer pipeline: " +
             why.value_or(settled == GST_STATE_CHANGE_ASYNC ? "it did not start within 20 s"
                                                            : "no reason given") +
             "; check it with `gst-launch-1.0` (ending in fakesink instead of "
             "appsink)");
  }
  // A live pipeline cannot be held back without its frames going stale (a
  // camera's driver queues them; videotestsrc is-live=true falls behind the
  // clock): the latest buffer wins.
  if (!drops_ && is_live_upstream(handles_->sink.get())) {
    gst_app_sink_set_drop(sink, TRUE);
    drops_ = true;
  }
}

uint64_t GstreamerPipeline::dropped() const noexcept {
  if (!last_sequence_) return 0;
  return *last_sequence_ + 1 > pulled_ ? *last_sequence_ + 1 - pulled_ : 0;
}

GstreamerPipeline::~GstreamerPipeline() {
  if (handles_ && handles_->pipeline) {
    gst_element_set_state(handles_->pipeline.get(), GST_STATE_NULL);
  }
}

GstreamerPipeline::Pulled GstreamerPipeline::pull(cv::Mat& image, std::string& why,
                                                  Arrival& arrival) {
  auto* sink = GST_APP_SINK(handles_->sink.get());
  if (error_) {
    why = *error_;
    return Pulled::error;
  }
  SamplePtr sample;
  while (!sample) {
    sample.reset(gst_app_sink_try_pull_sample(sink, kPullSlice));
    // Looked at while buffers still come: an element may fail without the
    // end of stream that usually follows. A buffer already in hand is still
    // delivered; the error ends the stream at the next pull.
    error_ = pending_error(handles_->bus.get());
    if (!sample && error_) {
      why = *error_;
      return Pulled::error;
    }
    if (!sample && stop_ != nullptr && stop_->load()) return Pulled::end_of_stream;
    if (!sample && gst_app_sink_is_eos(sink) != FALSE) {
      // The end of stream an element's failure sends may overtake its error.
      error_ = pending_error(handles_->bus.get());
      if (!error_) return Pulled::end_of_stream;
      why = *error_;
      return Pulled::error;
    }
  }
  GstVideoInfo info;
  if (gst_video_info_from_caps(&info, gst_sample_get_caps(sample.get())) == FALSE) {
    why = "appsink delivered a buffer without video caps";
    return Pulled::error;
  }
  if (GST_VIDEO_INFO_FPS_D(&info) > 0) {
    fps_ = static_cast<double>(GST_VIDEO_INFO_FPS_N(&info)) / GST_VIDEO_INFO_FPS_D(&info);
  }
  GstBuffer* buffer = gst_sample_get_buffer(sample.get());
  // Not found (a buffer list): taken as arrived now, right after the last.
  arrival = handles_->arrivals.find(buffer).value_or(
      Arrival{std::chrono::steady_clock::now(), last_sequence_ ? *last_sequence_ + 1 : 0});
  last_sequence_ = arrival.sequence;
  ++pulled_;
  GstMapInfo map;
  if (buffer == nullptr || gst_buffer_map(buffer, &map, GST_MAP_READ) == FALSE) {
    why = "appsink delivered a buffer that cannot be read";
    return Pulled::error;
  }
  const int type = GST_VIDEO_INFO_FORMAT(&info) == GST_VIDEO_FORMAT_GRAY8 ? CV_8UC1 : CV_8UC3;
  const auto stride = static_cast<size_t>(GST_VIDEO_INFO_PLANE_STRIDE(&info, 0));
  const cv::Mat view(GST_VIDEO_INFO_HEIGHT(&info), GST_VIDEO_INFO_WIDTH(&info), type, map.data,
                     stride);
  view.copyTo(image);  // the buffer goes back to GStreamer below
  gst_buffer_unmap(buffer, &map);
  return Pulled::frame;
}

}  // namespace monocle::detail
