#include "vtkISRMovieInfo.h"

extern "C"
{
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

namespace
{
struct Decoder
{
  AVFormatContext* Format = nullptr;
  AVCodecContext* Codec = nullptr;
  AVPacket* Packet = av_packet_alloc();
  AVFrame* Frame = av_frame_alloc();
  ~Decoder()
  {
    av_frame_free(&this->Frame);
    av_packet_free(&this->Packet);
    avcodec_free_context(&this->Codec);
    avformat_close_input(&this->Format);
  }
  int Receive()
  {
    int frames = 0;
    while (avcodec_receive_frame(this->Codec, this->Frame) == 0)
      ++frames;
    return frames;
  }
};
}

vtkISRMovieInfo vtkISRMovieInfo::Read(const std::string& path)
{
  vtkISRMovieInfo info;
  Decoder d;
  if (avformat_open_input(&d.Format, path.c_str(), nullptr, nullptr) < 0)
  {
    info.Error = path + ": not a movie FFmpeg can open";
    return info;
  }
  avformat_find_stream_info(d.Format, nullptr);
  info.Container = d.Format->iformat->name;
  const AVCodec* codec = nullptr;
  const int stream = av_find_best_stream(d.Format, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  if (stream < 0 || !codec)
  {
    info.Error = path + ": no video stream this FFmpeg decodes";
    return info;
  }
  const AVStream* video = d.Format->streams[stream];
  info.Codec = codec->name;
  info.Width = video->codecpar->width;
  info.Height = video->codecpar->height;
  // Ogg has no average rate: its stream's base rate is the frame rate.
  const AVRational rate = video->avg_frame_rate.num ? video->avg_frame_rate : video->r_frame_rate;
  if (rate.den)
    info.FramesPerSecond = av_q2d(rate);
  d.Codec = avcodec_alloc_context3(codec);
  if (!d.Codec || avcodec_parameters_to_context(d.Codec, video->codecpar) < 0 ||
      avcodec_open2(d.Codec, codec, nullptr) < 0)
  {
    info.Error = path + ": cannot open the " + info.Codec + " decoder";
    return info;
  }
  while (av_read_frame(d.Format, d.Packet) >= 0)
  {
    if (d.Packet->stream_index == stream && avcodec_send_packet(d.Codec, d.Packet) == 0)
      info.Frames += d.Receive();
    av_packet_unref(d.Packet);
  }
  avcodec_send_packet(d.Codec, nullptr);
  info.Frames += d.Receive();
  return info;
}
