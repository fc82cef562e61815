#pragma once
// Perceptual comparison of two images for the image regression tests.
//
// Metric: 1 - mean SSIM (Wang, Bovik, Sheikh & Simoncelli 2004, "Image quality assessment:
// from error visibility to structural similarity", IEEE TIP 13(4)) of the luminance
// Y = 0.299 R + 0.587 G + 0.114 B (Rec. 601), over 8 x 8 windows with uniform weights
// placed every 4 pixels, with the paper's constants C1 = (0.01 * 255)^2 and
// C2 = (0.03 * 255)^2.
//
// Scale, measured on 400x250 figures of the synthetic dam break (keelson-render-test):
//   0        the same figure drawn again (llvmpipe is deterministic on one machine)
//   0.004    the same slice from a mesh with 36 % more cells
//   0.016    the same plot or slice with another title
//   0.034    the same slice 0.05 s later (the front moved by 7 % of the tank)
//   0.050    another field on the same slice (alpha against p_rgh)
//   0.38     another figure (residuals against motions)
// Most of a figure is background and frame common to both images, so differences that
// matter stay small in the mean; the tests' threshold is therefore 0.01 (a changed title
// fails, rendering noise between machines, which changes edges only, passes).
// Images of different sizes are not comparable; compare() reports that as an error.

#include <filesystem>
#include <string>
#include <vector>

namespace keelson::testing {

struct RgbImage {
    int width = 0;
    int height = 0;
    std::vector<unsigned char> rgb;  // row by row, 3 bytes a pixel
};

// Reads an 8-bit RGB or RGBA PNG (alpha dropped). Throws std::runtime_error if it cannot.
RgbImage readPng(const std::filesystem::path& file);
void writePng(const RgbImage& image, const std::filesystem::path& file);

// 1 - mean SSIM as described above. Throws std::invalid_argument if the sizes differ or
// an image is smaller than one window.
double dissimilarity(const RgbImage& a, const RgbImage& b);

// The baseline in grey with the pixels that differ in red, brighter the more they differ.
RgbImage differenceImage(const RgbImage& actual, const RgbImage& baseline);

}  // namespace keelson::testing
