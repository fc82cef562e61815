#include "tests/image/ImageCompare.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

namespace keelson::testing {

namespace {

std::vector<double> luminance(const RgbImage& image)
{
    std::vector<double> y(static_cast<std::size_t>(image.width) * image.height);
    for (std::size_t i = 0; i < y.size(); ++i) {
        y[i] =
            0.299 * image.rgb[3 * i] + 0.587 * image.rgb[3 * i + 1] + 0.114 * image.rgb[3 * i + 2];
    }
    return y;
}

}  // namespace

RgbImage readPng(const std::filesystem::path& file)
{
    if (!std::filesystem::exists(file)) throw std::runtime_error("no image " + file.string());
    vtkNew<vtkPNGReader> reader;
    if (!reader->CanReadFile(file.string().c_str())) {
        throw std::runtime_error(file.string() + " is not a PNG image");
    }
    reader->SetFileName(file.string().c_str());
    reader->Update();
    vtkImageData* data = reader->GetOutput();
    auto* pixels = vtkUnsignedCharArray::SafeDownCast(data->GetPointData()->GetScalars());
    const int components = pixels ? pixels->GetNumberOfComponents() : 0;
    if (pixels == nullptr || components < 3) {
        throw std::runtime_error(file.string() + ": not an 8-bit RGB(A) image");
    }
    RgbImage image;
    const int* dims = data->GetDimensions();
    image.width = dims[0];
    image.height = dims[1];
    image.rgb.resize(static_cast<std::size_t>(image.width) * image.height * 3);
    // VTK's rows run bottom to top.
    for (int row = 0; row < image.height; ++row) {
        for (int col = 0; col < image.width; ++col) {
            const vtkIdType source =
                static_cast<vtkIdType>(image.height - 1 - row) * image.width + col;
            const std::size_t target = (static_cast<std::size_t>(row) * image.width + col) * 3;
            for (int c = 0; c < 3; ++c) {
                image.rgb[target + c] = pixels->GetValue(source * components + c);
            }
        }
    }
    return image;
}

void writePng(const RgbImage& image, const std::filesystem::path& file)
{
    vtkNew<vtkImageData> data;
    data->SetDimensions(image.width, image.height, 1);
    data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    auto* pixels = static_cast<unsigned char*>(data->GetScalarPointer());
    for (int row = 0; row < image.height; ++row) {
        std::copy_n(image.rgb.begin() + static_cast<std::ptrdiff_t>(row) * image.width * 3,
                    image.width * 3,
                    pixels + static_cast<std::ptrdiff_t>(image.height - 1 - row) * image.width * 3);
    }
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(file.string().c_str());
    writer->SetInputData(data);
    writer->Write();
    if (writer->GetErrorCode() != 0) throw std::runtime_error("cannot write " + file.string());
}

double dissimilarity(const RgbImage& a, const RgbImage& b)
{
    if (a.width != b.width || a.height != b.height) {
        throw std::invalid_argument("images of different sizes: " + std::to_string(a.width) + "x" +
                                    std::to_string(a.height) + " and " + std::to_string(b.width) +
                                    "x" + std::to_string(b.height));
    }
    constexpr int window = 8;
    constexpr int stride = 4;
    if (a.width < window || a.height < window) {
        throw std::invalid_argument("images smaller than the 8x8 SSIM window");
    }
    const std::vector<double> ya = luminance(a);
    const std::vector<double> yb = luminance(b);
    const double c1 = std::pow(0.01 * 255, 2);
    const double c2 = std::pow(0.03 * 255, 2);
    double sum = 0;
    long windows = 0;
    for (int y0 = 0; y0 + window <= a.height; y0 += stride) {
        for (int x0 = 0; x0 + window <= a.width; x0 += stride) {
            double ma = 0, mb = 0;
            for (int y = y0; y < y0 + window; ++y) {
                for (int x = x0; x < x0 + window; ++x) {
                    ma += ya[static_cast<std::size_t>(y) * a.width + x];
                    mb += yb[static_cast<std::size_t>(y) * a.width + x];
                }
            }
            constexpr double n = window * window;
            ma /= n;
            mb /= n;
            double va = 0, vb = 0, cov = 0;
            for (int y = y0; y < y0 + window; ++y) {
                for (int x = x0; x < x0 + window; ++x) {
                    const double da = ya[static_cast<std::size_t>(y) * a.width + x] - ma;
                    const double db = yb[static_cast<std::size_t>(y) * a.width + x] - mb;
                    va += da * da;
                    vb += db * db;
                    cov += da * db;
                }
            }
            // Sample (co)variances, as in the paper's eqs. (14)-(16).
            va /= n - 1;
            vb /= n - 1;
            cov /= n - 1;
            // SSIM, eq. (13).
            sum +=
                ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
            ++windows;
        }
    }
    return 1.0 - sum / windows;
}

RgbImage differenceImage(const RgbImage& actual, const RgbImage& baseline)
{
    RgbImage diff = baseline;
    if (actual.width != baseline.width || actual.height != baseline.height) return diff;
    for (std::size_t i = 0; i < diff.rgb.size(); i += 3) {
        int largest = 0;
        for (int c = 0; c < 3; ++c) {
            largest =
                std::max(largest, std::abs(int(actual.rgb[i + c]) - int(baseline.rgb[i + c])));
        }
        const auto grey = static_cast<unsigned char>(
            (0.299 * baseline.rgb[i] + 0.587 * baseline.rgb[i + 1] + 0.114 * baseline.rgb[i + 2]) *
                0.35 +
            160);
        if (largest > 8) {
            diff.rgb[i] = static_cast<unsigned char>(std::min(255, 128 + largest));
            diff.rgb[i + 1] = 0;
            diff.rgb[i + 2] = 0;
        } else {
            diff.rgb[i] = diff.rgb[i + 1] = diff.rgb[i + 2] = grey;
        }
    }
    return diff;
}

}  // namespace keelson::testing
