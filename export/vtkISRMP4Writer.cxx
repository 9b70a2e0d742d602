#include "vtkISRMP4Writer.h"

#include "vtkErrorCode.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"

extern "C"
{
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <string>

/// The FFmpeg objects of one movie; each freed by Close() whatever state Start() left them in.
struct vtkISRMP4Writer::Encoder
{
  AVFormatContext* Format = nullptr;
  AVCodecContext* Codec = nullptr;
  AVStream* Stream = nullptr;
  AVFrame* Frame = nullptr;
  AVPacket* Packet = nullptr;
  SwsContext* Convert = nullptr;
  int Width = 0;
  int Height = 0;
  int Components = 0;
  int64_t FramesSent = 0;
  bool HeaderWritten = false;
  std::string EncoderName;

  /// Sends `frame` (nullptr: drain) and writes every packet the encoder returns; false on error.
  bool Encode(AVFrame* frame)
  {
    if (avcodec_send_frame(this->Codec, frame) < 0)
      return false;
    for (;;)
    {
      const int received = avcodec_receive_packet(this->Codec, this->Packet);
      if (received == AVERROR(EAGAIN) || received == AVERROR_EOF)
        return true;
      if (received < 0)
        return false;
      // Each frame lasts one tick: without a duration the MP4 edit list ends at the last frame's
      // start and players (and FFmpeg's demuxer) drop that frame.
      this->Packet->duration = 1;
      av_packet_rescale_ts(this->Packet, this->Codec->time_base, this->Stream->time_base);
      this->Packet->stream_index = this->Stream->index;
      if (av_interleaved_write_frame(this->Format, this->Packet) < 0)
        return false;
    }
  }

  void Close()
  {
    if (this->HeaderWritten)
      av_write_trailer(this->Format);
    this->HeaderWritten = false;
    if (this->Format && this->Format->pb)
      avio_closep(&this->Format->pb);
    avformat_free_context(this->Format);
    this->Format = nullptr;
    avcodec_free_context(&this->Codec);
    av_frame_free(&this->Frame);
    av_packet_free(&this->Packet);
    sws_freeContext(this->Convert);
    this->Convert = nullptr;
    this->Stream = nullptr;
  }
};

vtkStandardNewMacro(vtkISRMP4Writer);

vtkISRMP4Writer::vtkISRMP4Writer() = default;

vtkISRMP4Writer::~vtkISRMP4Writer()
{
  if (this->Internal)
    this->Internal->Close();
}

void vtkISRMP4Writer::Fail(unsigned long code, const char* what)
{
  this->Error = 1;
  this->SetErrorCode(code);
  vtkErrorMacro(<< (this->FileName ? this->FileName : "(no file name)") << ": " << what);
}

const char* vtkISRMP4Writer::GetEncoderName() const
{
  return this->Internal ? this->Internal->EncoderName.c_str() : "";
}

void vtkISRMP4Writer::Start()
{
  this->Error = 0;
  this->SetErrorCode(vtkErrorCode::NoError);
  if (this->Internal)
    return this->Fail(InitError, "the movie is already started");
  if (!this->FileName || !*this->FileName)
    return this->Fail(vtkErrorCode::NoFileNameError, "no file name");
  vtkImageData* input = this->GetImageDataInput(0);
  if (!input)
    return this->Fail(NoInputError, "no input image");
  this->GetInputAlgorithm(0, 0)->UpdateWholeExtent();
  int dimensions[3];
  input->GetDimensions(dimensions);
  if (dimensions[0] % 2 || dimensions[1] % 2)
    return this->Fail(InitError, "width and height must be even for H.264 4:2:0");
  this->Internal = std::make_unique<Encoder>();
  Encoder& e = *this->Internal;
  e.Width = dimensions[0];
  e.Height = dimensions[1];
  e.Components = input->GetNumberOfScalarComponents();
  if (input->GetScalarType() != VTK_UNSIGNED_CHAR || (e.Components != 3 && e.Components != 4))
    return this->Fail(InitError, "the input must be unsigned char RGB or RGBA");

  // FFmpeg's own info lines (libx264's statistics) are not for the user of a viewer.
  av_log_set_level(AV_LOG_ERROR);
  if (avformat_alloc_output_context2(&e.Format, nullptr, "mp4", this->FileName) < 0 || !e.Format)
    return this->Fail(InitError, "FFmpeg has no MP4 muxer");
  const AVCodec* codec = avcodec_find_encoder(AV_CODEC_ID_H264);
  if (!codec)
    codec = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
  if (!codec)
    return this->Fail(CanNotCompress, "FFmpeg has neither an H.264 nor an MPEG-4 encoder");
  e.EncoderName = codec->name;
  e.Stream = avformat_new_stream(e.Format, nullptr);
  e.Codec = avcodec_alloc_context3(codec);
  e.Frame = av_frame_alloc();
  e.Packet = av_packet_alloc();
  if (!e.Stream || !e.Codec || !e.Frame || !e.Packet)
    return this->Fail(vtkErrorCode::OutOfDiskSpaceError, "out of memory");

  AVCodecContext* c = e.Codec;
  c->width = e.Width;
  c->height = e.Height;
  c->time_base = AVRational{ 1, this->Rate };
  c->framerate = AVRational{ this->Rate, 1 };
  c->gop_size = this->Rate;
  c->pix_fmt = AV_PIX_FMT_YUV420P;
  c->color_range = AVCOL_RANGE_MPEG;
  if (codec->id == AV_CODEC_ID_H264)
  {
    av_opt_set(c->priv_data, "preset", "veryfast", 0);
    av_opt_set_int(c->priv_data, "crf", this->ConstantRateFactor, 0);
  }
  else
    c->bit_rate = static_cast<int64_t>(e.Width) * e.Height * this->Rate / 4; // ~0.25 bit a pixel
  if (e.Format->oformat->flags & AVFMT_GLOBALHEADER)
    c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (avcodec_open2(c, codec, nullptr) < 0)
    return this->Fail(CanNotCompress, "cannot open the video encoder");
  avcodec_parameters_from_context(e.Stream->codecpar, c);
  e.Stream->time_base = c->time_base;

  e.Frame->format = c->pix_fmt;
  e.Frame->width = e.Width;
  e.Frame->height = e.Height;
  if (av_frame_get_buffer(e.Frame, 0) < 0)
    return this->Fail(vtkErrorCode::OutOfDiskSpaceError, "out of memory");
  e.Convert = sws_getContext(e.Width, e.Height, e.Components == 4 ? AV_PIX_FMT_RGBA : AV_PIX_FMT_RGB24,
    e.Width, e.Height, AV_PIX_FMT_YUV420P, SWS_BICUBIC, nullptr, nullptr, nullptr);
  if (!e.Convert)
    return this->Fail(CanNotFormat, "cannot convert RGB to YUV");

  if (avio_open(&e.Format->pb, this->FileName, AVIO_FLAG_WRITE) < 0)
    return this->Fail(vtkErrorCode::CannotOpenFileError, "cannot open the file for writing");
  AVDictionary* options = nullptr;
  av_dict_set(&options, "movflags", "faststart", 0);
  const int header = avformat_write_header(e.Format, &options);
  av_dict_free(&options);
  if (header < 0)
    return this->Fail(vtkErrorCode::CannotOpenFileError, "cannot write the MP4 header");
  e.HeaderWritten = true;
}

void vtkISRMP4Writer::Write()
{
  if (this->Error || !this->Internal || !this->Internal->HeaderWritten)
    return;
  Encoder& e = *this->Internal;
  this->GetInputAlgorithm(0, 0)->UpdateWholeExtent();
  vtkImageData* input = this->GetImageDataInput(0);
  int dimensions[3];
  input->GetDimensions(dimensions);
  if (dimensions[0] != e.Width || dimensions[1] != e.Height ||
      input->GetNumberOfScalarComponents() != e.Components)
    return this->Fail(ChangedResolutionError, "a frame's size differs from the first frame's");
  if (av_frame_make_writable(e.Frame) < 0)
    return this->Fail(vtkErrorCode::OutOfDiskSpaceError, "out of memory");
  // VTK's rows run bottom-up: start at the last row and step backwards.
  const int stride = e.Width * e.Components;
  const uint8_t* rows[4] = { static_cast<const uint8_t*>(input->GetScalarPointer()) +
                               static_cast<std::ptrdiff_t>(e.Height - 1) * stride,
    nullptr, nullptr, nullptr };
  const int strides[4] = { -stride, 0, 0, 0 };
  sws_scale(e.Convert, rows, strides, 0, e.Height, e.Frame->data, e.Frame->linesize);
  e.Frame->pts = e.FramesSent++;
  if (!e.Encode(e.Frame))
    this->Fail(vtkErrorCode::OutOfDiskSpaceError, "cannot encode or write a frame");
}

void vtkISRMP4Writer::End()
{
  if (!this->Internal)
    return;
  if (!this->Error && this->Internal->HeaderWritten && !this->Internal->Encode(nullptr))
    this->Fail(vtkErrorCode::OutOfDiskSpaceError, "cannot write the last frames");
  this->Internal->Close();
  this->Internal.reset();
}

void vtkISRMP4Writer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Rate: " << this->Rate << "\n";
  os << indent << "ConstantRateFactor: " << this->ConstantRateFactor << "\n";
}
