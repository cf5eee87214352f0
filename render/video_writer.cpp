#include "render/video_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
}

#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include "render/atomic_file.h"
#include "render/ffmpeg_error.h"
#include "render/yuv_frame.h"

namespace pronk::render {

struct VideoWriter::Impl {
  VideoSettings settings;
  std::unique_ptr<AtomicFile> file;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  bool header_written = false, finished = false;
  int frames = 0;  // encoded (worker thread)
  int added = 0;   // handed to add_frame (caller's thread)

  // Encoding runs on its own thread, a frame or two behind the renderer, so that x264
  // and llvmpipe share the cores instead of taking turns. Frames reach the encoder in
  // the order they were added, so the file does not depend on the timing.
  static constexpr std::size_t kQueueDepth = 2;
  std::thread worker;
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<YuvFrame> queue;      // waiting to be encoded
  std::vector<YuvFrame> spare;     // encoded, their memory reused for the next frames
  bool closing = false;
  std::exception_ptr error;     // the worker's failure, rethrown to the caller
  YuvFrame filling;             // the frame add_frame is filling (caller's thread)

  void run() {
    while (true) {
      YuvFrame img;
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return !queue.empty() || closing; });
        if (queue.empty()) return;
        img = std::move(queue.front());
        queue.pop_front();
      }
      try {
        encode_image(img);
      } catch (...) {
        std::lock_guard lock(mutex);
        error = std::current_exception();
        queue.clear();
        closing = true;
        changed.notify_all();
        return;
      }
      std::lock_guard lock(mutex);
      spare.push_back(std::move(img));
      changed.notify_all();
    }
  }

  void stop_worker() {
    {
      std::lock_guard lock(mutex);
      closing = true;
    }
    changed.notify_all();
    if (worker.joinable()) worker.join();
  }

  void encode_image(const YuvFrame& image) {
    int rc = av_frame_make_writable(frame);
    if (rc < 0) throw RenderError("could not reuse the video frame: " + av_error_text(rc));
    // The planes are already yuv420p; only the encoder's row padding differs.
    const std::uint8_t* planes[3] = {image.y.data(), image.u.data(), image.v.data()};
    for (int p = 0; p < 3; ++p) {
      const int w = p == 0 ? image.width : image.width / 2, h = p == 0 ? image.height : image.height / 2;
      for (int row = 0; row < h; ++row)
        std::memcpy(frame->data[p] + static_cast<std::ptrdiff_t>(row) * frame->linesize[p],
                    planes[p] + static_cast<std::size_t>(row) * w, static_cast<std::size_t>(w));
    }
    frame->pts = frames++;
    encode(frame);
  }

  ~Impl() {
    stop_worker();
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }

  // Sends a frame (or nullptr to flush) and writes every packet the encoder returns.
  void encode(AVFrame* f) {
    int rc = avcodec_send_frame(codec, f);
    if (rc < 0) throw RenderError("the H.264 encoder refused a frame: " + av_error_text(rc));
    while (true) {
      rc = avcodec_receive_packet(codec, packet);
      if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
      if (rc < 0) throw RenderError("H.264 encoding failed: " + av_error_text(rc));
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      rc = av_interleaved_write_frame(format, packet);
      if (rc < 0) throw RenderError("could not write to " + file->final_path().string() + ": " + av_error_text(rc));
    }
  }
};

VideoWriter::VideoWriter(const std::filesystem::path& path, const VideoSettings& settings)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.settings = settings;
  if (settings.width < 2 || settings.height < 2 || settings.width % 2 || settings.height % 2)
    throw RenderError("video size " + std::to_string(settings.width) + "x" + std::to_string(settings.height) +
                      " must be positive and even in both directions (H.264 yuv420p)");
  if (settings.fps < 1 || settings.fps > 240)
    throw RenderError("video frame rate " + std::to_string(settings.fps) + " is outside 1..240");
  check_writable(path);
  d.file = std::make_unique<AtomicFile>(path);
  const std::string temp = d.file->temp_path().string();
  // libav* report to stderr by default; errors still arrive here as return codes.
  av_log_set_level(AV_LOG_ERROR);

  // The temporary name has no .mp4 ending, so the container is named explicitly.
  int rc = avformat_alloc_output_context2(&d.format, nullptr, "mp4", temp.c_str());
  if (rc < 0 || !d.format) throw RenderError("libavformat has no MP4 muxer: " + av_error_text(rc));
  const AVCodec* encoder = avcodec_find_encoder_by_name("libx264");
  if (!encoder) encoder = avcodec_find_encoder(AV_CODEC_ID_H264);
  if (!encoder) throw RenderError("libavcodec has no H.264 encoder (libx264)");
  d.stream = avformat_new_stream(d.format, nullptr);
  d.codec = avcodec_alloc_context3(encoder);
  if (!d.stream || !d.codec) throw RenderError("out of memory setting up the video encoder");
  d.codec->width = settings.width;
  d.codec->height = settings.height;
  d.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  d.codec->time_base = AVRational{1, settings.fps};
  d.codec->framerate = AVRational{settings.fps, 1};
  d.codec->gop_size = 2 * settings.fps;
  // One x264 thread: pronk render's drawers keep the other cores busy (x264's own frame
  // threads only took turns with them, for 1 ms more CPU per frame), and the video's
  // bytes then do not depend on how many cores the machine has.
  d.codec->thread_count = 1;
  // The frames are BT.601 limited range (render/yuv_frame.h); say so, so players convert back alike.
  d.codec->colorspace = AVCOL_SPC_SMPTE170M;
  d.codec->color_primaries = AVCOL_PRI_SMPTE170M;
  d.codec->color_trc = AVCOL_TRC_SMPTE170M;
  d.codec->color_range = AVCOL_RANGE_MPEG;
  if (d.format->oformat->flags & AVFMT_GLOBALHEADER) d.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  av_opt_set(d.codec->priv_data, "preset", settings.preset.c_str(), 0);
  av_opt_set(d.codec->priv_data, "crf", std::to_string(settings.crf).c_str(), 0);
  if (!settings.x264_params.empty() && av_opt_set(d.codec->priv_data, "x264-params", settings.x264_params.c_str(), 0) < 0)
    throw RenderError("x264 does not take the options " + settings.x264_params);
  rc = avcodec_open2(d.codec, encoder, nullptr);
  if (rc < 0) throw RenderError("could not open the H.264 encoder: " + av_error_text(rc));
  rc = avcodec_parameters_from_context(d.stream->codecpar, d.codec);
  if (rc < 0) throw RenderError("could not set the video stream parameters: " + av_error_text(rc));
  d.stream->time_base = d.codec->time_base;
  d.stream->avg_frame_rate = d.codec->framerate;

  rc = avio_open(&d.format->pb, temp.c_str(), AVIO_FLAG_WRITE);
  if (rc < 0) throw RenderError("cannot write " + path.string() + ": " + av_error_text(rc));
  AVDictionary* opts = nullptr;
  // The index at the front lets a browser start playing before the whole file arrived.
  av_dict_set(&opts, "movflags", "+faststart", 0);
  rc = avformat_write_header(d.format, &opts);
  av_dict_free(&opts);
  if (rc < 0) throw RenderError("could not start the MP4 file " + path.string() + ": " + av_error_text(rc));
  d.header_written = true;

  d.frame = av_frame_alloc();
  d.packet = av_packet_alloc();
  if (!d.frame || !d.packet) throw RenderError("out of memory setting up the video encoder");
  d.frame->format = AV_PIX_FMT_YUV420P;
  d.frame->width = settings.width;
  d.frame->height = settings.height;
  rc = av_frame_get_buffer(d.frame, 0);
  if (rc < 0) throw RenderError("could not allocate a video frame: " + av_error_text(rc));
  d.worker = std::thread([&d] { d.run(); });
}

VideoWriter::~VideoWriter() = default;

int VideoWriter::frames_written() const { return impl_->added; }

void VideoWriter::add_frame(const Image& image) {
  check_size(image.width, image.height);
  YuvFrame& slot = next_slot();
  rgb_to_yuv420(image, slot);
  queue_slot();
}

void VideoWriter::add_frame(const YuvFrame& frame) {
  check_size(frame.width, frame.height);
  YuvFrame& slot = next_slot();
  slot.width = frame.width;
  slot.height = frame.height;
  slot.y.assign(frame.y.begin(), frame.y.end());
  slot.u.assign(frame.u.begin(), frame.u.end());
  slot.v.assign(frame.v.begin(), frame.v.end());
  queue_slot();
}

void VideoWriter::swap_in_frame(YuvFrame& frame) {
  check_size(frame.width, frame.height);
  if (frame.y.size() != std::size_t(frame.width) * std::size_t(frame.height) ||
      frame.u.size() != std::size_t(frame.width / 2) * std::size_t(frame.height / 2) || frame.v.size() != frame.u.size())
    throw RenderError("a yuv420p frame's planes do not match its size");
  std::swap(next_slot(), frame);
  queue_slot();
}

void VideoWriter::check_size(int width, int height) const {
  const Impl& d = *impl_;
  if (d.finished) throw RenderError("a frame was added to a finished video");
  if (width != d.settings.width || height != d.settings.height)
    throw RenderError("a frame of " + std::to_string(width) + "x" + std::to_string(height) +
                      " was added to a video of " + std::to_string(d.settings.width) + "x" +
                      std::to_string(d.settings.height));
}

// Waits for room in the queue and returns memory for the frame (an encoded frame's).
YuvFrame& VideoWriter::next_slot() {
  Impl& d = *impl_;
  std::unique_lock lock(d.mutex);
  d.changed.wait(lock, [&] { return d.queue.size() < Impl::kQueueDepth || d.error; });
  if (d.error) std::rethrow_exception(d.error);
  d.filling = YuvFrame();
  if (!d.spare.empty()) {
    d.filling = std::move(d.spare.back());
    d.spare.pop_back();
  }
  return d.filling;
}

void VideoWriter::queue_slot() {
  Impl& d = *impl_;
  std::lock_guard lock(d.mutex);
  d.queue.push_back(std::move(d.filling));
  ++d.added;
  d.changed.notify_all();
}

void VideoWriter::finish() {
  Impl& d = *impl_;
  if (d.finished) return;
  d.stop_worker();
  if (d.error) std::rethrow_exception(d.error);
  d.encode(nullptr);
  const int rc = av_write_trailer(d.format);
  if (rc < 0) throw RenderError("could not finish the MP4 file " + d.file->final_path().string() + ": " + av_error_text(rc));
  avio_closep(&d.format->pb);
  d.file->commit();
  d.finished = true;
}

}  // namespace pronk::render
