#include "fpas/render/video_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <system_error>

#include "fpas/common/error.h"
#include "fpas/common/output_file.h"

namespace fpas::render {

namespace {

std::string AvError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, text, sizeof text);
  return text;
}

}  // namespace

struct VideoEncoder::Codec {
  AVFormatContext* format = nullptr;
  AVCodecContext* encoder = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* scaler = nullptr;
  bool header_written = false;

  ~Codec() {
    sws_freeContext(scaler);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&encoder);
    if (format != nullptr) {
      if (format->pb != nullptr) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }

  /// Sends a frame (nullptr flushes) and writes every packet the encoder has ready.
  void Encode(AVFrame* input) {
    int status = avcodec_send_frame(encoder, input);
    if (status < 0) throw std::runtime_error("video: encoding failed: " + AvError(status));
    while ((status = avcodec_receive_packet(encoder, packet)) >= 0) {
      // Each frame lasts one tick of 1 / fps. Left 0, the muxer guesses the last frame's duration
      // and at some rates the MP4 edit list then ends a frame early (players show one less).
      if (packet->duration == 0) packet->duration = 1;
      av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
      packet->stream_index = stream->index;
      status = av_interleaved_write_frame(format, packet);
      if (status < 0) throw std::runtime_error("video: writing failed: " + AvError(status));
    }
    if (status != AVERROR(EAGAIN) && status != AVERROR_EOF) throw std::runtime_error("video: encoder error: " + AvError(status));
  }
};

VideoEncoder::VideoEncoder(const std::filesystem::path& file, int width, int height, const VideoOptions& options)
    : file_(file), codec_(std::make_unique<Codec>()) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    throw InputError("video '" + file.string() + "': size " + std::to_string(width) + "x" + std::to_string(height) +
                     " must be positive and even (yuv420p)");
  }
  if (options.fps < 1 || options.fps > 240) throw InputError("video fps " + std::to_string(options.fps) + " must be in [1, 240]");
  CheckOutputFile(file_, "video");
  partial_ = PartialPathOf(file_);
  try {  // a constructor that throws runs no destructor: remove the partial file here
    av_log_set_level(AV_LOG_ERROR);  // x264's statistics are noise on a CLI's stderr
    Codec& c = *codec_;
    if (avformat_alloc_output_context2(&c.format, nullptr, "mp4", partial_.c_str()) < 0 || c.format == nullptr) {
      throw std::runtime_error("video: no MP4 muxer in this FFmpeg build");
    }
    const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
    if (h264 == nullptr) h264 = avcodec_find_encoder(AV_CODEC_ID_H264);
    if (h264 == nullptr) throw std::runtime_error("video: no H.264 encoder in this FFmpeg build");
    c.stream = avformat_new_stream(c.format, nullptr);
    c.encoder = avcodec_alloc_context3(h264);
    c.encoder->width = width;
    c.encoder->height = height;
    c.encoder->time_base = AVRational{1, options.fps};
    c.encoder->framerate = AVRational{options.fps, 1};
    c.encoder->pix_fmt = AV_PIX_FMT_YUV420P;  // without it x264 writes 4:4:4, which many players refuse
    c.encoder->gop_size = 2 * options.fps;
    if (c.format->oformat->flags & AVFMT_GLOBALHEADER) c.encoder->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    av_opt_set(c.encoder->priv_data, "preset", options.preset, 0);
    av_opt_set(c.encoder->priv_data, "crf", std::to_string(options.crf).c_str(), 0);
    int status = avcodec_open2(c.encoder, h264, nullptr);
    if (status < 0) throw std::runtime_error("video: cannot open the H.264 encoder: " + AvError(status));
    avcodec_parameters_from_context(c.stream->codecpar, c.encoder);
    c.stream->time_base = c.encoder->time_base;
    status = avio_open(&c.format->pb, partial_.c_str(), AVIO_FLAG_WRITE);
    if (status < 0) throw InputError("video: cannot write '" + partial_.string() + "': " + AvError(status));
    status = avformat_write_header(c.format, nullptr);
    if (status < 0) throw std::runtime_error("video: cannot write the MP4 header: " + AvError(status));
    c.header_written = true;
    c.frame = av_frame_alloc();
    c.frame->format = AV_PIX_FMT_YUV420P;
    c.frame->width = width;
    c.frame->height = height;
    if (av_frame_get_buffer(c.frame, 0) < 0) throw std::runtime_error("video: out of memory");
    c.packet = av_packet_alloc();
    c.scaler = sws_getContext(width, height, AV_PIX_FMT_BGRA, width, height, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr,
                              nullptr, nullptr);
  } catch (...) {
    codec_.reset();
    RemovePartialFile(file_);
    throw;
  }
}

VideoEncoder::~VideoEncoder() {
  if (!finished_) {
    codec_.reset();
    RemovePartialFile(file_);
  }
}

void VideoEncoder::AddFrame(const Image& image) {
  Codec& c = *codec_;
  if (image.width != c.encoder->width || image.height != c.encoder->height) {
    throw std::invalid_argument("video: frame size differs from the video size");
  }
  av_frame_make_writable(c.frame);
  const std::uint8_t* source[] = {image.bgra.data()};
  const int source_stride[] = {4 * image.width};
  sws_scale(c.scaler, source, source_stride, 0, image.height, c.frame->data, c.frame->linesize);
  c.frame->pts = frames_++;
  c.Encode(c.frame);
}

void VideoEncoder::Finish() {
  if (finished_) return;
  try {
    codec_->Encode(nullptr);
  } catch (...) {
    codec_.reset();
    RemovePartialFile(file_);
    throw;
  }
  const int trailer = av_write_trailer(codec_->format);
  codec_.reset();
  if (trailer < 0) {
    RemovePartialFile(file_);
    throw InputError("video: cannot finish '" + file_.string() + "': " + AvError(trailer) + " (disk full?)");
  }
  finished_ = true;  // committed or removed below, never left
  CommitPartialFile(file_, "video");
}

VideoInfo ProbeVideo(const std::filesystem::path& file) {
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, file.c_str(), nullptr, nullptr) < 0) throw InputError("cannot open video '" + file.string() + "'");
  VideoInfo info;
  if (avformat_find_stream_info(format, nullptr) >= 0) {
    const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (index >= 0) {
      const AVCodecParameters* p = format->streams[index]->codecpar;
      info.width = p->width;
      info.height = p->height;
      info.codec = avcodec_get_name(p->codec_id);
      const char* pixel_format = av_get_pix_fmt_name(static_cast<AVPixelFormat>(p->format));
      info.pixel_format = pixel_format != nullptr ? pixel_format : "";
      AVPacket* packet = av_packet_alloc();
      while (av_read_frame(format, packet) >= 0) {
        if (packet->stream_index == index) ++info.frames;
        av_packet_unref(packet);
      }
      av_packet_free(&packet);
      if (format->duration > 0) info.duration_s = static_cast<double>(format->duration) / AV_TIME_BASE;
    }
  }
  avformat_close_input(&format);
  return info;
}

}  // namespace fpas::render
