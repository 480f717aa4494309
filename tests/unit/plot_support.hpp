// Test helpers for figures: a PNG read back with cairo, pixels as 0xRRGGBB.
#pragma once

#include <cairo.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hal::test {

inline std::string read_file_bytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

class Image {
public:
    explicit Image(const std::string& png) : bytes_(png) {
        surface_ = cairo_image_surface_create_from_png_stream(&Image::read, this);
        if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
            cairo_surface_destroy(surface_);
            throw std::runtime_error("not a PNG");
        }
    }
    ~Image() { cairo_surface_destroy(surface_); }
    Image(const Image&) = delete;
    Image& operator=(const Image&) = delete;

    int width() const { return cairo_image_surface_get_width(surface_); }
    int height() const { return cairo_image_surface_get_height(surface_); }
    // The pixel's colour (opaque images: alpha ignored).
    unsigned pixel(int x, int y) const {
        const unsigned char* data = cairo_image_surface_get_data(surface_);
        std::uint32_t p;
        std::memcpy(&p, data + static_cast<std::ptrdiff_t>(y) * cairo_image_surface_get_stride(surface_) + 4 * x, 4);
        return p & 0xffffffu;
    }

private:
    static cairo_status_t read(void* closure, unsigned char* data, unsigned int length) {
        Image* self = static_cast<Image*>(closure);
        if (self->at_ + length > self->bytes_.size()) return CAIRO_STATUS_READ_ERROR;
        std::memcpy(data, self->bytes_.data() + self->at_, length);
        self->at_ += length;
        return CAIRO_STATUS_SUCCESS;
    }
    std::string bytes_;
    std::size_t at_ = 0;
    cairo_surface_t* surface_ = nullptr;
};

}  // namespace hal::test
