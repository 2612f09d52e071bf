#include "render/video_writer.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "analysis/atomic_output.h"
#include "analysis/interrupt_cleanup.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace elevsim {

namespace {

std::string av_error(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

void check(int code, const std::string& what) {
  if (code < 0) throw std::runtime_error(what + ": " + av_error(code));
}

}  // namespace

struct VideoWriter::Impl {
  std::filesystem::path target, temp;
  AVFormatContext* fmt = nullptr;
  AVCodecContext* enc = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  int width = 0, height = 0;
  bool finished = false;

  void drain(bool flush) {
    if (flush) check(avcodec_send_frame(enc, nullptr), "H.264 encoder");
    while (true) {
      const int r = avcodec_receive_packet(enc, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      check(r, "H.264 encoder");
      if (packet->duration == 0) packet->duration = 1;  // one frame, so the last frame counts in the duration
      av_packet_rescale_ts(packet, enc->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(fmt, packet), "writing " + target.string());
    }
  }

  ~Impl() {
    if (sws) sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&enc);
    if (fmt) {
      if (fmt->pb) avio_closep(&fmt->pb);
      avformat_free_context(fmt);
    }
    if (!finished && !temp.empty()) {
      std::error_code ec;
      std::filesystem::remove(temp, ec);
      unregister_for_cleanup(temp);
    }
  }
};

VideoWriter::VideoWriter(std::filesystem::path file, int width, int height, int fps) : impl_(new Impl) {
  Impl& m = *impl_;
  try {
    if (width <= 0 || height <= 0 || width % 2 || height % 2)
      throw std::runtime_error("video size " + std::to_string(width) + "x" + std::to_string(height) +
                               ": width and height must be positive and even");
    m.target = file;
    m.temp = hidden_sibling(file, ".partial-", ".mp4");
    register_for_cleanup(m.temp);  // an interrupted render leaves no partial video
    m.width = width;
    m.height = height;
    av_log_set_level(AV_LOG_ERROR);  // the encoder's statistics are not for the terminal
    const AVCodec* codec = avcodec_find_encoder(AV_CODEC_ID_H264);
    if (!codec) throw std::runtime_error("FFmpeg has no H.264 encoder (libavcodec built without libx264)");
    check(avformat_alloc_output_context2(&m.fmt, nullptr, "mp4", m.temp.c_str()), "MP4 muxer");
    m.stream = avformat_new_stream(m.fmt, nullptr);
    m.enc = avcodec_alloc_context3(codec);
    if (!m.stream || !m.enc) throw std::runtime_error("FFmpeg: out of memory");
    m.enc->width = width;
    m.enc->height = height;
    m.enc->time_base = AVRational{1, fps};
    m.enc->framerate = AVRational{fps, 1};
    m.enc->gop_size = fps;
    m.enc->pix_fmt = AV_PIX_FMT_YUV420P;
    m.enc->thread_count = 2;
    if (m.fmt->oformat->flags & AVFMT_GLOBALHEADER) m.enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    av_opt_set(m.enc->priv_data, "preset", "veryfast", 0);
    av_opt_set(m.enc->priv_data, "crf", "23", 0);
    check(avcodec_open2(m.enc, codec, nullptr), "H.264 encoder");
    check(avcodec_parameters_from_context(m.stream->codecpar, m.enc), "H.264 stream");
    m.stream->time_base = m.enc->time_base;
    check(avio_open(&m.fmt->pb, m.temp.c_str(), AVIO_FLAG_WRITE), "cannot write " + m.temp.string());
    check(avformat_write_header(m.fmt, nullptr), "MP4 header");
    m.frame = av_frame_alloc();
    m.packet = av_packet_alloc();
    m.frame->format = AV_PIX_FMT_YUV420P;
    m.frame->width = width;
    m.frame->height = height;
    check(av_frame_get_buffer(m.frame, 0), "frame buffer");
    m.sws = sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr,
                           nullptr, nullptr);
    if (!m.sws) throw std::runtime_error("swscale: no RGB to YUV conversion");
  } catch (...) {
    delete impl_;
    throw;
  }
}

VideoWriter::~VideoWriter() { delete impl_; }

void VideoWriter::add(const RgbImage& img) {
  Impl& m = *impl_;
  if (img.width != m.width || img.height != m.height) throw std::logic_error("VideoWriter: frame size changed");
  check(av_frame_make_writable(m.frame), "frame buffer");
  const uint8_t* src[1] = {img.rgb.data()};
  const int stride[1] = {3 * img.width};
  sws_scale(m.sws, src, stride, 0, img.height, m.frame->data, m.frame->linesize);
  m.frame->pts = frames_++;
  check(avcodec_send_frame(m.enc, m.frame), "H.264 encoder");
  m.drain(false);
}

void VideoWriter::finish() {
  Impl& m = *impl_;
  m.drain(true);
  check(av_write_trailer(m.fmt), "MP4 trailer");
  avio_closep(&m.fmt->pb);
  std::filesystem::rename(m.temp, m.target);
  unregister_for_cleanup(m.temp);
  m.finished = true;
}

void write_png(const std::filesystem::path& file, const RgbImage& img) {
  const AVCodec* codec = avcodec_find_encoder(AV_CODEC_ID_PNG);
  if (!codec) throw std::runtime_error("FFmpeg has no PNG encoder");
  struct Owned {  // freed on every way out
    AVCodecContext* c = nullptr;
    AVFrame* f = av_frame_alloc();
    AVPacket* p = av_packet_alloc();
    ~Owned() {
      av_packet_free(&p);
      av_frame_free(&f);
      avcodec_free_context(&c);
    }
  } o;
  o.c = avcodec_alloc_context3(codec);
  AVCodecContext* c = o.c;
  AVFrame* f = o.f;
  AVPacket* p = o.p;
  c->width = img.width;
  c->height = img.height;
  c->pix_fmt = AV_PIX_FMT_RGB24;
  c->time_base = AVRational{1, 1};
  check(avcodec_open2(c, codec, nullptr), "PNG encoder");
  f->format = AV_PIX_FMT_RGB24;
  f->width = img.width;
  f->height = img.height;
  check(av_frame_get_buffer(f, 0), "frame buffer");
  for (int y = 0; y < img.height; ++y)
    std::memcpy(f->data[0] + y * f->linesize[0], img.rgb.data() + 3 * y * img.width, 3 * img.width);
  check(avcodec_send_frame(c, f), "PNG encoder");
  check(avcodec_send_frame(c, nullptr), "PNG encoder");
  std::string bytes;
  while (avcodec_receive_packet(c, p) == 0) {
    bytes.append(reinterpret_cast<const char*>(p->data), p->size);
    av_packet_unref(p);
  }
  write_file_atomically(file, bytes);
}

namespace {

// decodes every frame of the first video stream; calls on_frame(index, RGB image)
template <class F>
void decode_all(const std::filesystem::path& file, VideoInfo& info, F on_frame) {
  struct Owned {  // freed on every way out
    AVFormatContext* fmt = nullptr;
    AVCodecContext* dec = nullptr;
    AVFrame* frame = av_frame_alloc();
    AVPacket* pkt = av_packet_alloc();
    SwsContext* sws = nullptr;
    ~Owned() {
      if (sws) sws_freeContext(sws);
      av_packet_free(&pkt);
      av_frame_free(&frame);
      avcodec_free_context(&dec);
      avformat_close_input(&fmt);
    }
  } o;
  check(avformat_open_input(&o.fmt, file.c_str(), nullptr, nullptr), "cannot open " + file.string());
  check(avformat_find_stream_info(o.fmt, nullptr), "stream info");
  const int si = av_find_best_stream(o.fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  check(si, "no video stream in " + file.string());
  AVStream* st = o.fmt->streams[si];
  const AVCodec* codec = avcodec_find_decoder(st->codecpar->codec_id);
  if (!codec) throw std::runtime_error("no decoder");
  o.dec = avcodec_alloc_context3(codec);
  check(avcodec_parameters_to_context(o.dec, st->codecpar), "decoder");
  check(avcodec_open2(o.dec, codec, nullptr), "decoder");
  info.width = st->codecpar->width;
  info.height = st->codecpar->height;
  info.codec = codec->name;
  info.duration_s = o.fmt->duration > 0 ? o.fmt->duration / static_cast<double>(AV_TIME_BASE) : 0;
  info.fps = av_q2d(st->avg_frame_rate);
  auto receive = [&] {
    while (avcodec_receive_frame(o.dec, o.frame) == 0) {
      if (!o.sws)
        o.sws = sws_getContext(o.frame->width, o.frame->height, static_cast<AVPixelFormat>(o.frame->format),
                               o.frame->width, o.frame->height, AV_PIX_FMT_RGB24, SWS_POINT, nullptr, nullptr, nullptr);
      RgbImage img;
      img.width = o.frame->width;
      img.height = o.frame->height;
      img.rgb.resize(3 * img.width * img.height);
      uint8_t* dst[1] = {img.rgb.data()};
      const int stride[1] = {3 * img.width};
      sws_scale(o.sws, o.frame->data, o.frame->linesize, 0, o.frame->height, dst, stride);
      on_frame(info.frames++, std::move(img));
    }
  };
  while (av_read_frame(o.fmt, o.pkt) >= 0) {
    if (o.pkt->stream_index == si) {
      check(avcodec_send_packet(o.dec, o.pkt), "decoding");
      receive();
    }
    av_packet_unref(o.pkt);
  }
  avcodec_send_packet(o.dec, nullptr);
  receive();
}

}  // namespace

VideoInfo probe_video(const std::filesystem::path& file, const std::vector<long>& keep) {
  VideoInfo info;
  decode_all(file, info, [&](long i, RgbImage img) {
    if (std::find(keep.begin(), keep.end(), i) != keep.end()) info.sample.push_back(std::move(img));
  });
  return info;
}

RgbImage read_png(const std::filesystem::path& file) {
  VideoInfo info;
  RgbImage out;
  decode_all(file, info, [&](long, RgbImage img) { out = std::move(img); });
  if (info.frames != 1) throw std::runtime_error(file.string() + ": not a single image");
  return out;
}

}  // namespace elevsim
