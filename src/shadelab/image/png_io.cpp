// The PNG encoder (ISA-L's igzip, in parallel strips) and the libpng decoder behind png_io.h; the
// file itself is written by core/output_file.h.
#include "shadelab/image/png_io.h"

#include <isa-l/igzip_lib.h>
#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <memory>
#include <new>
#include <vector>

#include "shadelab/core/error.h"
#include "shadelab/core/output_file.h"
#include "shadelab/core/parallel.h"

namespace shadelab {
namespace {

[[noreturn]] void failOutput(const std::string& path, const std::string& why) {
    throw Error(ErrorKind::Output, path + ": cannot write: " + why);
}

// The encoder writes the PNG itself (signature, IHDR, IDAT, IEND) around a deflate of its own
// choosing, rather than through libpng, so that the image can be compressed in strips on every
// core: libpng compresses one row after another on one thread. The choices:
// - Up on every row: one subtraction per byte, vectorised. Paeth gives smaller files but costs
//   several operations and branches per byte in plain C++, and adaptive filtering would try
//   every filter on every row.
// - ISA-L's igzip at level 1 (Debian's libisal), with its SIMD Adler-32: far quicker than zlib's
//   quickest, Z_RLE (whose time is mostly per input byte whatever the level), for files of about
//   the same size.
// - Strips of about kStripBytes, each deflated alone and joined into one zlib stream (as pigz
//   does): each strip starts with an empty history, which costs little of the size.
//   The strips depend on the image size alone, so the file is the same on any number of
//   threads.
constexpr std::size_t kStripBytes = std::size_t(1) << 20;
constexpr std::uint8_t kUpFilter = 2;  // the PNG filter type byte

// The Up filter (PNG specification, 9.2): each byte less the byte above it; above is a row of
// zeros for the first row.
void filterRowUp(const std::uint8_t* __restrict row, const std::uint8_t* __restrict above,
                 std::size_t bytes, std::uint8_t* __restrict out) {
    out[0] = kUpFilter;
    for (std::size_t i = 0; i < bytes; ++i)
        out[i + 1] = static_cast<std::uint8_t>(row[i] - above[i]);
}

// One strip of rows, filtered and deflated (raw deflate: no zlib header or checksum) into its
// slice of a shared output buffer.
struct Strip {
    int firstRow = 0, rowCount = 0;
    unsigned char* out = nullptr;  // the slice: room for stripCapacity of the strip
    std::size_t capacity = 0;
    std::size_t size = 0;     // bytes written
    std::uint32_t adler = 1;  // Adler-32 of the strip's filtered bytes
    std::size_t filteredBytes = 0;
};

// Room for a strip's deflate data: zlib's bound, which allows for stored blocks (igzip's worst
// case, incompressible input, is the input plus stored-block headers), and igzip's largest block
// header.
std::size_t stripCapacity(std::size_t filteredBytes) {
    return compressBound(static_cast<uLong>(filteredBytes)) + ISAL_DEF_MAX_HDR_SIZE + 64;
}

// igzip's stream and its level-1 buffer, per thread and reused strip after strip: fresh, their
// pages would fault in for every strip. The small buffer size: a larger one touches more memory
// and gains nothing at a strip's size.
struct IgzipState {
    isal_zstream stream;
    std::uint8_t levelBuffer[ISAL_DEF_LVL1_SMALL];
};

// igzip's level-1 body (isal_deflate_icf_body_hash_hist_01/02/04 in ISA-L 2.30, Debian's
// libisal2) mishashes the third byte of a stream that has no history yet: on its path for the
// first byte it hashes a register that still holds the isal_zstream's address (shifted right by
// 16) instead of the input, so input position 2 goes into a hash table slot chosen by where the
// stream lies in memory. A later match search that looks in that slot may find position 2 and
// pick another, equally valid match: the same pixels, other bytes, for about one strip in a
// thousand, varying from run to run with the address space layout.
// The body runs on only while more than ISAL_LOOK_AHEAD bytes follow (16 when flushing), so each
// strip first deflates kPrimeBytes alone with a SYNC_FLUSH: the body then encodes the first
// byte and stops before it files the mishashed one, and igzip's finish routine, which hashes
// the input, takes the other 16. That costs a few bytes per strip (a small block and the sync
// marker), and the strip's history goes on: the later bytes may still match the first 17.
constexpr std::uint32_t kPrimeBytes = 17;

void deflateStrip(const PngRaster& image, bool last, Strip& strip, const std::string& path) {
    const std::size_t rowBytes = image.rowBytes();
    const std::size_t filteredRowBytes = rowBytes + 1;
    thread_local std::unique_ptr<IgzipState> state;
    if (!state) state.reset(new IgzipState);  // left uninitialised: isal_deflate_init sets it up
    isal_zstream& z = state->stream;
    isal_deflate_init(&z);
    z.level = 1;
    z.level_buf = state->levelBuffer;
    z.level_buf_size = sizeof state->levelBuffer;
    z.gzip_flag = IGZIP_DEFLATE;
    // A few rows at a time through a small buffer that stays in cache, rather than the whole
    // strip filtered first: that would be as large as the image, in fresh memory.
    constexpr int kRowsPerBatch = 8;
    std::vector<std::uint8_t> filtered(filteredRowBytes * kRowsPerBatch);
    std::vector<std::uint8_t> zeroRow(strip.firstRow == 0 ? rowBytes : 0, 0);
    z.next_out = strip.out;
    z.avail_out = static_cast<std::uint32_t>(strip.capacity);  // strips are about kStripBytes
    bool ok = true;
    const int endRow = strip.firstRow + strip.rowCount;
    for (int y = strip.firstRow; ok && y < endRow; y += kRowsPerBatch) {
        int batch = std::min(kRowsPerBatch, endRow - y);
        for (int k = 0; k < batch; ++k) {
            const std::uint8_t* above = y + k == 0 ? zeroRow.data() : image.row(y + k - 1);
            filterRowUp(image.row(y + k), above, rowBytes, &filtered[k * filteredRowBytes]);
        }
        const auto batchBytes = static_cast<std::uint32_t>(filteredRowBytes * batch);
        strip.adler = isal_adler32(strip.adler, filtered.data(), batchBytes);
        strip.filteredBytes += batchBytes;
        z.next_in = filtered.data();
        z.avail_in = batchBytes;
        const bool lastBatch = y + batch >= endRow;
        if (y == strip.firstRow && (batchBytes > kPrimeBytes || !lastBatch)) {
            // (A batch of 17 bytes or fewer goes all to igzip's finish routine, which sets the
            // history up as well.)
            const std::uint32_t primeBytes = std::min(kPrimeBytes, batchBytes);
            z.avail_in = primeBytes;
            z.end_of_stream = 0;
            z.flush = SYNC_FLUSH;
            ok = isal_deflate(&z) == COMP_OK && z.avail_in == 0 &&
                 z.internal_state.state == ZSTATE_NEW_HDR;
            if (!ok) break;
            z.avail_in = batchBytes - primeBytes;  // next_in has moved past the primed bytes
        }
        // The last strip ends the deflate stream; the others end byte-aligned with a full flush
        // (no final block), so that the next strip's data follows on (as pigz joins its pieces).
        z.end_of_stream = last && lastBatch;
        z.flush = lastBatch && !last ? FULL_FLUSH : NO_FLUSH;
        ok = isal_deflate(&z) == COMP_OK && z.avail_in == 0;
    }
    ok = ok && z.internal_state.state == (last ? ZSTATE_END : ZSTATE_NEW_HDR);
    strip.size = z.total_out;
    if (!ok) failOutput(path, "the PNG encoder failed");
}

void storeBigEndian(unsigned char* p, std::uint32_t value) {
    p[0] = static_cast<unsigned char>(value >> 24);
    p[1] = static_cast<unsigned char>(value >> 16);
    p[2] = static_cast<unsigned char>(value >> 8);
    p[3] = static_cast<unsigned char>(value);
}

// Appends a chunk (PNG specification, 5.3) of size bytes: the length, the type, the data that
// fill writes at the pointer it is given, and the CRC-32 of type and data.
template <typename Fill>
void appendChunk(std::vector<unsigned char>& png, const char* type, std::size_t size, Fill fill) {
    const std::size_t at = png.size();
    png.resize(at + 12 + size);
    unsigned char* chunk = png.data() + at;
    storeBigEndian(chunk, static_cast<std::uint32_t>(size));
    std::memcpy(chunk + 4, type, 4);
    fill(chunk + 8);
    storeBigEndian(chunk + 8 + size,
                   static_cast<std::uint32_t>(crc32(0, chunk + 4, static_cast<uInt>(size + 4))));
}

// A PNG file in the pieces it is written in: the strips' deflate data stays where the threads
// put it, between a head (signature, IHDR, the IDAT chunk's length and type, the zlib header)
// and a tail (the Adler-32, the IDAT chunk's CRC-32, IEND). (Copying them into one buffer would
// clear and fault in fresh pages on one thread.)
struct EncodedPng {
    std::vector<unsigned char> head;
    std::unique_ptr<unsigned char[]> output;  // the strips' slices
    std::vector<Strip> strips;
    std::vector<unsigned char> tail;
};

EncodedPng encodePng(const PngRaster& image, const std::string& path, int threads) {
    if (image.width <= 0 || image.height <= 0 || image.width > (1 << 24) ||
        image.height > (1 << 24)) {
        failOutput(path, "no PNG can hold an image of " + std::to_string(image.width) + "x" +
                             std::to_string(image.height) + " pixels");
    }
    const std::size_t filteredRowBytes = image.rowBytes() + 1;
    const int stripRows = static_cast<int>(std::clamp<std::size_t>(
        kStripBytes / filteredRowBytes, 1, static_cast<std::size_t>(image.height)));
    const int stripCount = (image.height + stripRows - 1) / stripRows;
    EncodedPng png;
    std::vector<Strip>& strips = png.strips;
    strips.resize(static_cast<std::size_t>(stripCount));
    std::size_t totalCapacity = 0;
    for (int s = 0; s < stripCount; ++s) {
        Strip& strip = strips[static_cast<std::size_t>(s)];
        strip.firstRow = s * stripRows;
        strip.rowCount = std::min(stripRows, image.height - strip.firstRow);
        strip.capacity = stripCapacity(filteredRowBytes * static_cast<std::size_t>(strip.rowCount));
        totalCapacity += strip.capacity;
    }
    // One allocation for every strip's output, not value-initialised: only the pages that
    // compressed bytes land in are touched, faulting in fresh memory being costly (one buffer
    // per strip would make each a fresh mapping).
    png.output.reset(new unsigned char[totalCapacity]);
    unsigned char* const output = png.output.get();
    std::size_t offset = 0;
    for (Strip& strip : strips) {
        strip.out = output + offset;
        offset += strip.capacity;
    }
    parallelFor(stripCount, threads, [&](int s) {
        deflateStrip(image, s + 1 == stripCount, strips[static_cast<std::size_t>(s)], path);
    });

    // The zlib stream: header, the strips' deflate data in order, the Adler-32 of it all.
    std::size_t zlibBytes = 2 + 4;
    uLong adler = 1;
    for (const Strip& strip : strips) {
        zlibBytes += strip.size;
        adler = adler32_combine(adler, strip.adler, static_cast<z_off_t>(strip.filteredBytes));
    }
    static constexpr unsigned char kSignature[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    png.head.assign(std::begin(kSignature), std::end(kSignature));
    appendChunk(png.head, "IHDR", 13, [&](unsigned char* p) {
        storeBigEndian(p, static_cast<std::uint32_t>(image.width));
        storeBigEndian(p + 4, static_cast<std::uint32_t>(image.height));
        // The bit depth, the colour type (0 grey, 2 RGB, 6 RGBA), deflate, adaptive filtering
        // (the only method), no interlace.
        const unsigned char colourType = image.channels == 1 ? 0 : image.channels == 3 ? 2 : 6;
        const unsigned char rest[] = {static_cast<unsigned char>(image.bitDepth), colourType, 0, 0,
                                      0};
        std::memcpy(p + 8, rest, sizeof rest);
    });
    // tEXt (PNG specification, 11.3.4.3): a Latin-1 keyword, a zero byte, the text.
    // (The bindings captured by name: clang 14 does not capture structured bindings.)
    for (const auto& [keyword, text] : image.text)
        appendChunk(png.head, "tEXt", keyword.size() + 1 + text.size(),
                    [&keyword = keyword, &text = text](unsigned char* p) {
                        std::memcpy(p, keyword.data(), keyword.size());
                        p[keyword.size()] = 0;
                        std::memcpy(p + keyword.size() + 1, text.data(), text.size());
                    });
    // IDAT: its length and type, then the zlib header: deflate with a 32 KiB window, "fastest
    // compression", no dictionary (the pair a multiple of 31).
    const unsigned char idatStart[] = {0, 0, 0, 0, 'I', 'D', 'A', 'T', 0x78, 0x01};
    const std::size_t at = png.head.size();
    png.head.insert(png.head.end(), std::begin(idatStart), std::end(idatStart));
    storeBigEndian(png.head.data() + at, static_cast<std::uint32_t>(zlibBytes));
    // The chunk's CRC-32 runs over its type and data: the zlib header, the strips, the Adler-32.
    uLong crc = crc32(0, png.head.data() + at + 4, 4 + 2);
    for (const Strip& strip : strips) crc = crc32(crc, strip.out, static_cast<uInt>(strip.size));
    png.tail.resize(8);
    storeBigEndian(png.tail.data(), static_cast<std::uint32_t>(adler));
    crc = crc32(crc, png.tail.data(), 4);
    storeBigEndian(png.tail.data() + 4, static_cast<std::uint32_t>(crc));
    appendChunk(png.tail, "IEND", 0, [](unsigned char*) {});
    return png;
}

}  // namespace

void writePng(const Image& image, const std::string& path, int threads) {
    if (image.alpha.empty()) {
        writePng(PngRaster{image.width, image.height, image.pixels.data(), 3, 8, {}}, path,
                 threads);
        return;
    }
    // RGBA, interleaved here: only a frame with an alpha channel pays for the copy.
    const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
    if (image.alpha.size() != n || image.pixels.size() != 3 * n)
        failOutput(path, "the alpha channel is not the image's size");
    std::vector<std::uint8_t> rgba(4 * n);
    for (std::size_t i = 0; i < n; ++i) {
        std::memcpy(&rgba[4 * i], &image.pixels[3 * i], 3);
        rgba[4 * i + 3] = image.alpha[i];
    }
    writePng(PngRaster{image.width, image.height, rgba.data(), 4, 8, {}}, path, threads);
}

void writePng(const PngRaster& image, const std::string& path, int threads) {
    const EncodedPng png = encodePng(image, path, threads);
    std::vector<OutputPiece> pieces = {{png.head.data(), png.head.size()}};
    for (const Strip& strip : png.strips) pieces.push_back({strip.out, strip.size});
    pieces.push_back({png.tail.data(), png.tail.size()});
    writeOutputFile(path, pieces);
}

Image readPng(const std::string& path) {
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&png, path.c_str()))
        throw Error(ErrorKind::Input, path + ": cannot read PNG: " + png.message);
    const bool hasAlpha = (png.format & PNG_FORMAT_FLAG_ALPHA) != 0;
    png.format = hasAlpha ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB;
    Image image(static_cast<int>(png.width), static_cast<int>(png.height));
    std::vector<std::uint8_t> rgba(hasAlpha ? image.pixels.size() / 3 * 4 : 0);
    if (!png_image_finish_read(&png, nullptr, hasAlpha ? rgba.data() : image.pixels.data(), 0,
                               nullptr)) {
        std::string why = png.message;
        png_image_free(&png);
        throw Error(ErrorKind::Input, path + ": cannot read PNG: " + why);
    }
    if (hasAlpha) {
        image.alpha.resize(rgba.size() / 4);
        for (std::size_t i = 0; i < image.alpha.size(); ++i) {
            std::memcpy(&image.pixels[3 * i], &rgba[4 * i], 3);
            image.alpha[i] = rgba[4 * i + 3];
        }
    }
    return image;
}

}  // namespace shadelab
