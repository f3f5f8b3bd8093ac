#ifndef tfadReferenceCodecs_h
#define tfadReferenceCodecs_h

// The codecs TFAD is measured against, slice by slice as a DICOM file stores them: CharLS
// (JPEG-LS), OpenJPEG (JPEG 2000, reversible 5/3) and OpenJPH (HTJ2K, JPEG 2000's
// high-throughput block coder, reversible 5/3), all lossless at 12 bits. Shared by the codec
// benchmark and the test of the figures docs/Results.md quotes from it.
#include <charls/charls.h>
#include <openjpeg.h>
#include <openjph/ojph_arch.h> // OJPH_EXPORT, which the other headers use
#include <openjph/ojph_codestream.h>
#include <openjph/ojph_file.h>
#include <openjph/ojph_mem.h>
#include <openjph/ojph_params.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace tfad::benchmarks
{
/** One 12-bit slice as JPEG-LS. */
inline std::vector<std::uint8_t>
CharLsEncode(const std::int16_t * pixels, std::uint32_t width, std::uint32_t height)
{
  const charls::frame_info   frame{ width, height, 12, 1 };
  std::vector<std::uint16_t> slice(std::size_t(width) * height);
  std::memcpy(slice.data(), pixels, slice.size() * 2);
  charls::jpegls_encoder encoder;
  encoder.frame_info(frame);
  std::vector<std::uint8_t> encoded(encoder.estimated_destination_size());
  encoder.destination(encoded);
  encoded.resize(encoder.encode(slice));
  return encoded;
}

inline void
CharLsDecode(const std::vector<std::uint8_t> & bytes, std::int16_t * out)
{
  charls::jpegls_decoder decoder(bytes, true);
  decoder.decode(out, decoder.destination_size());
}

/** An OpenJPEG stream over a byte vector, both ways. */
struct MemoryStream
{
  std::vector<std::uint8_t> bytes;
  std::size_t               position = 0;

  opj_stream_t * Open(bool input)
  {
    opj_stream_t * stream = opj_stream_create(1 << 16, input ? OPJ_TRUE : OPJ_FALSE);
    opj_stream_set_user_data(stream, this, nullptr);
    opj_stream_set_user_data_length(stream, bytes.size());
    opj_stream_set_read_function(stream, [](void * buffer, OPJ_SIZE_T n, void * user) -> OPJ_SIZE_T {
      auto *            s = static_cast<MemoryStream *>(user);
      const std::size_t left = s->bytes.size() - s->position;
      if (left == 0)
      {
        return OPJ_SIZE_T(-1);
      }
      n = std::min<std::size_t>(n, left);
      std::memcpy(buffer, s->bytes.data() + s->position, n);
      s->position += n;
      return n;
    });
    opj_stream_set_write_function(stream, [](void * buffer, OPJ_SIZE_T n, void * user) -> OPJ_SIZE_T {
      auto * s = static_cast<MemoryStream *>(user);
      s->bytes.resize(std::max(s->bytes.size(), s->position + n));
      std::memcpy(s->bytes.data() + s->position, buffer, n);
      s->position += n;
      return n;
    });
    opj_stream_set_skip_function(stream, [](OPJ_OFF_T n, void * user) -> OPJ_OFF_T {
      auto * s = static_cast<MemoryStream *>(user);
      s->position = std::size_t(OPJ_OFF_T(s->position) + n);
      return n;
    });
    opj_stream_set_seek_function(stream, [](OPJ_OFF_T n, void * user) -> OPJ_BOOL {
      static_cast<MemoryStream *>(user)->position = std::size_t(n);
      return OPJ_TRUE;
    });
    return stream;
  }
};

/** One 12-bit slice as a lossless JPEG 2000 code stream. */
inline std::vector<std::uint8_t>
OpenJpegEncode(const std::int16_t * pixels, std::uint32_t width, std::uint32_t height)
{
  opj_image_cmptparm_t component{};
  component.dx = component.dy = 1;
  component.w = width;
  component.h = height;
  component.prec = 12;
  component.sgnd = 0;
  opj_image_t * image = opj_image_create(1, &component, OPJ_CLRSPC_GRAY);
  image->x1 = width;
  image->y1 = height;
  for (std::size_t n = 0; n < std::size_t(width) * height; ++n)
  {
    image->comps[0].data[n] = pixels[n];
  }
  opj_cparameters_t parameters;
  opj_set_default_encoder_parameters(&parameters);
  parameters.tcp_numlayers = 1;
  parameters.tcp_rates[0] = 0; // lossless
  parameters.cp_disto_alloc = 1;
  parameters.irreversible = 0; // the reversible 5/3
  opj_codec_t * codec = opj_create_compress(OPJ_CODEC_J2K);
  opj_setup_encoder(codec, &parameters, image);
  MemoryStream   memory;
  opj_stream_t * stream = memory.Open(false);
  const bool     ok = opj_start_compress(codec, image, stream) && opj_encode(codec, stream) && opj_end_compress(codec, stream);
  opj_stream_destroy(stream);
  opj_destroy_codec(codec);
  opj_image_destroy(image);
  if (!ok)
  {
    throw std::runtime_error("OpenJPEG could not encode");
  }
  return memory.bytes;
}

inline void
OpenJpegDecode(const std::vector<std::uint8_t> & bytes, std::int16_t * out)
{
  MemoryStream memory{ bytes, 0 };
  opj_dparameters_t parameters;
  opj_set_default_decoder_parameters(&parameters);
  opj_codec_t * codec = opj_create_decompress(OPJ_CODEC_J2K);
  opj_setup_decoder(codec, &parameters);
  opj_stream_t * stream = memory.Open(true);
  opj_image_t *  image = nullptr;
  const bool     ok = opj_read_header(stream, codec, &image) && opj_decode(codec, stream, image) &&
                  opj_end_decompress(codec, stream);
  if (ok)
  {
    const std::size_t count = std::size_t(image->comps[0].w) * image->comps[0].h;
    for (std::size_t n = 0; n < count; ++n)
    {
      out[n] = static_cast<std::int16_t>(image->comps[0].data[n]);
    }
  }
  opj_image_destroy(image);
  opj_stream_destroy(stream);
  opj_destroy_codec(codec);
  if (!ok)
  {
    throw std::runtime_error("OpenJPEG could not decode");
  }
}

/** One 12-bit slice as a lossless HTJ2K code stream: OpenJPH's defaults (five levels, 64 x 64
 *  code blocks), as its own `ojph_compress -reversible true` writes. */
inline std::vector<std::uint8_t>
OpenJphEncode(const std::int16_t * pixels, std::uint32_t width, std::uint32_t height)
{
  ojph::codestream codestream;
  ojph::param_siz  siz = codestream.access_siz();
  siz.set_image_extent(ojph::point(width, height));
  siz.set_num_components(1);
  siz.set_component(0, ojph::point(1, 1), 12, false);
  siz.set_image_offset(ojph::point(0, 0));
  siz.set_tile_size(ojph::size(width, height));
  siz.set_tile_offset(ojph::point(0, 0));
  ojph::param_cod cod = codestream.access_cod();
  cod.set_num_decomposition(5);
  cod.set_block_dims(64, 64);
  cod.set_color_transform(false);
  cod.set_reversible(true);
  codestream.set_planar(false);
  ojph::mem_outfile file;
  file.open();
  codestream.write_headers(&file);
  ojph::ui32       component = 0;
  ojph::line_buf * line = codestream.exchange(nullptr, component);
  for (std::uint32_t y = 0; y < height; ++y)
  {
    std::copy(pixels + std::size_t(y) * width, pixels + std::size_t(y + 1) * width, line->i32);
    line = codestream.exchange(line, component);
  }
  codestream.flush();
  std::vector<std::uint8_t> encoded(file.get_data(), file.get_data() + file.tell());
  codestream.close(); // closes the file too: its bytes are copied first
  return encoded;
}

inline void
OpenJphDecode(const std::vector<std::uint8_t> & bytes, std::int16_t * out)
{
  ojph::codestream codestream;
  ojph::mem_infile file;
  file.open(bytes.data(), bytes.size());
  codestream.read_headers(&file);
  codestream.create();
  const ojph::point extent = codestream.access_siz().get_image_extent();
  for (std::uint32_t y = 0; y < extent.y; ++y)
  {
    ojph::ui32             component = 0;
    const ojph::line_buf * line = codestream.pull(component);
    for (std::uint32_t x = 0; x < extent.x; ++x)
    {
      out[std::size_t(y) * extent.x + x] = static_cast<std::int16_t>(line->i32[x]);
    }
  }
  codestream.close();
}

} // namespace tfad::benchmarks

#endif
