// decode_video (declared in video_writer.h): reads a video back through libavformat and
// libavcodec, for the tests that check what `pronk render` wrote.
#include <memory>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include "render/ffmpeg_error.h"
#include "render/video_writer.h"

namespace pronk::render {

namespace {

struct Decoder {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  ~Decoder() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    avformat_close_input(&format);
  }
};

}  // namespace

std::vector<Image> decode_video(const std::filesystem::path& path, VideoInfo* info) {
  Decoder d;
  const std::string name = path.string();
  int rc = avformat_open_input(&d.format, name.c_str(), nullptr, nullptr);
  if (rc < 0) throw RenderError("cannot open the video " + name + ": " + av_error_text(rc));
  rc = avformat_find_stream_info(d.format, nullptr);
  if (rc < 0) throw RenderError("cannot read the streams of " + name + ": " + av_error_text(rc));
  const AVCodec* decoder = nullptr;
  const int index = av_find_best_stream(d.format, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
  if (index < 0 || !decoder) throw RenderError("the file " + name + " has no decodable video stream");
  AVStream* stream = d.format->streams[index];
  d.codec = avcodec_alloc_context3(decoder);
  avcodec_parameters_to_context(d.codec, stream->codecpar);
  // One thread: decoding then reports frames in a fixed order with no thread pool.
  d.codec->thread_count = 1;
  rc = avcodec_open2(d.codec, decoder, nullptr);
  if (rc < 0) throw RenderError("cannot open the decoder for " + name + ": " + av_error_text(rc));
  if (info) {
    info->width = d.codec->width;
    info->height = d.codec->height;
    info->fps = av_q2d(stream->avg_frame_rate);
    info->codec = decoder->name;
    const char* pf = av_get_pix_fmt_name(d.codec->pix_fmt);
    info->pixel_format = pf ? pf : "";
  }
  d.frame = av_frame_alloc();
  d.packet = av_packet_alloc();
  std::vector<Image> frames;
  auto drain = [&]() {
    while (true) {
      const int r = avcodec_receive_frame(d.codec, d.frame);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      if (r < 0) throw RenderError("decoding " + name + " failed: " + av_error_text(r));
      Image img(d.frame->width, d.frame->height);
      d.sws = sws_getCachedContext(d.sws, d.frame->width, d.frame->height, static_cast<AVPixelFormat>(d.frame->format),
                                   img.width, img.height, AV_PIX_FMT_RGB24, SWS_BILINEAR, nullptr, nullptr, nullptr);
      if (!d.sws) throw RenderError("libswscale cannot convert the frames of " + name + " to RGB");
      std::uint8_t* dst[1] = {img.rgb.data()};
      const int stride[1] = {img.width * 3};
      sws_scale(d.sws, d.frame->data, d.frame->linesize, 0, d.frame->height, dst, stride);
      frames.push_back(std::move(img));
    }
  };
  while (av_read_frame(d.format, d.packet) >= 0) {
    if (d.packet->stream_index == index) {
      rc = avcodec_send_packet(d.codec, d.packet);
      if (rc < 0) {
        av_packet_unref(d.packet);
        throw RenderError("decoding " + name + " failed: " + av_error_text(rc));
      }
      drain();
    }
    av_packet_unref(d.packet);
  }
  avcodec_send_packet(d.codec, nullptr);
  drain();
  return frames;
}

}  // namespace pronk::render
