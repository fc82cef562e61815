#include "io/render/SceneCamera.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include <vtkCamera.h>

namespace keelson::render {

namespace {

// Fraction of the region left empty around the data, so outlines are not cut.
constexpr double margin = 1.04;

Vec3 toVec3(const double* v)
{
    return Vec3(v[0], v[1], v[2]);
}

std::array<Vec3, 8> corners(const std::array<double, 6>& b)
{
    std::array<Vec3, 8> c;
    for (int i = 0; i < 8; ++i) {
        c[i] = Vec3(b[(i & 1) ? 1 : 0], b[(i & 2) ? 3 : 2], b[(i & 4) ? 5 : 4]);
    }
    return c;
}

}  // namespace

std::optional<CameraPreset> cameraPresetFromString(const std::string& name)
{
    if (name == "side") return CameraPreset::Side;
    if (name == "top") return CameraPreset::Top;
    if (name == "bow") return CameraPreset::Bow;
    if (name == "stern") return CameraPreset::Stern;
    if (name == "iso") return CameraPreset::Iso;
    if (name == "fit") return CameraPreset::Fit;
    return std::nullopt;
}

const char* toString(CameraPreset preset)
{
    switch (preset) {
        case CameraPreset::Side:
            return "side";
        case CameraPreset::Top:
            return "top";
        case CameraPreset::Bow:
            return "bow";
        case CameraPreset::Stern:
            return "stern";
        case CameraPreset::Iso:
            return "iso";
        case CameraPreset::Fit:
            return "fit";
    }
    return "fit";
}

CameraFrame cameraFrame(const Vec3& gravity, const std::optional<Vec3>& thicknessDirection)
{
    CameraFrame frame;
    frame.up = gravity.norm() > 0 ? Vec3(-gravity.normalized()) : Vec3::UnitZ();
    Vec3 longitudinal = Vec3::UnitX() - frame.up.dot(Vec3::UnitX()) * frame.up;
    if (longitudinal.norm() < 1e-6)
        longitudinal = Vec3::UnitY() - frame.up.dot(Vec3::UnitY()) * frame.up;
    frame.longitudinal = longitudinal.normalized();
    frame.transverse = frame.up.cross(frame.longitudinal);
    if (thicknessDirection && thicknessDirection->norm() > 0) {
        // Keep the transverse axis's sense, so "side" still shows the bow to the right.
        Vec3 t = thicknessDirection->normalized();
        if (t.dot(frame.transverse) < 0) t = -t;
        if (std::abs(t.dot(frame.up)) < 0.99) {
            frame.transverse = (t - t.dot(frame.up) * frame.up).normalized();
            frame.longitudinal = frame.transverse.cross(frame.up);
        }
    }
    return frame;
}

double placeCamera(vtkCamera* camera, CameraPreset preset, const CameraFrame& frame,
                   const std::array<double, 6>& bounds, double aspect, const ViewRegion& region)
{
    double emptyLeft = 0;
    Vec3 direction = frame.transverse;  // from the camera towards the data
    Vec3 viewUp = frame.up;
    bool perspective = false;
    switch (preset) {
        case CameraPreset::Side:
            direction = frame.transverse;
            break;
        case CameraPreset::Top:
            direction = -frame.up;
            viewUp = frame.transverse;
            break;
        case CameraPreset::Bow:
            direction = -frame.longitudinal;
            break;
        case CameraPreset::Stern:
            direction = frame.longitudinal;
            break;
        case CameraPreset::Iso:
            direction = -(0.8 * frame.longitudinal - 1.0 * frame.transverse + 0.7 * frame.up);
            perspective = true;
            break;
        case CameraPreset::Fit:
            direction = toVec3(camera->GetDirectionOfProjection());
            viewUp = toVec3(camera->GetViewUp());
            perspective = camera->GetParallelProjection() == 0;
            break;
    }
    direction.normalize();
    const Vec3 right = direction.cross(viewUp).normalized();
    viewUp = right.cross(direction);

    const std::array<Vec3, 8> box = corners(bounds);
    const Vec3 centre = 0.5 * (box[0] + box[7]);
    const double width = std::max(region.xMax - region.xMin, 0.05);
    const double height = std::max(region.yMax - region.yMin, 0.05);
    // vtkCamera's window centre translates the projection by minus itself (in [-1, 1]
    // normalised device coordinates); the negative of the region's middle therefore brings
    // the focal point to the middle of the region.
    camera->SetWindowCenter(1.0 - region.xMin - region.xMax, 1.0 - region.yMin - region.yMax);
    camera->SetViewUp(viewUp.data());
    double diagonal = (box[7] - box[0]).norm();
    if (!(diagonal > 0)) diagonal = 1.0;

    if (!perspective) {
        // Orthographic: the parallel scale is half the visible height in world units.
        double halfRight = 0, halfUp = 0;
        for (const Vec3& c : box) {
            halfRight = std::max(halfRight, std::abs((c - centre).dot(right)));
            halfUp = std::max(halfUp, std::abs((c - centre).dot(viewUp)));
        }
        double scale = std::max(halfUp / height, halfRight / (width * aspect)) * margin;
        if (!(scale > 0)) scale = 0.5 * diagonal;
        camera->ParallelProjectionOn();
        camera->SetFocalPoint(centre.data());
        const Vec3 position = centre - 2.0 * diagonal * direction;
        camera->SetPosition(position.data());
        camera->SetParallelScale(scale);
        if (region.alignRight) {
            // Half the data's width in normalised device coordinates, and the centre that
            // puts its right edge (plus the margin) on the region's right edge.
            const double halfWidth = halfRight / (scale * aspect);
            const double centre = 2.0 * region.xMax - 1.0 - margin * halfWidth;
            camera->SetWindowCenter(-centre, 1.0 - region.yMin - region.yMax);
            const double leftEdge = 0.5 * (centre - margin * halfWidth + 1.0);
            emptyLeft = std::max(0.0, leftEdge - region.xMin);
        }
    } else {
        // Perspective: the nearest distance at which every corner projects inside the
        // region, |r| / (d + z) <= tan(angle/2) * aspect * width and likewise upwards.
        const double angle = 30.0;
        const double tanHalf = std::tan(0.5 * angle * 3.14159265358979323846 / 180.0);
        double distance = 0;
        for (const Vec3& c : box) {
            const Vec3 d = c - centre;
            const double depth = d.dot(direction);
            distance = std::max(
                distance, std::abs(d.dot(right)) * margin / (tanHalf * aspect * width) - depth);
            distance =
                std::max(distance, std::abs(d.dot(viewUp)) * margin / (tanHalf * height) - depth);
        }
        distance = std::max(distance, 0.6 * diagonal);
        camera->ParallelProjectionOff();
        camera->SetViewAngle(angle);
        camera->SetFocalPoint(centre.data());
        const Vec3 position = centre - distance * direction;
        camera->SetPosition(position.data());
    }
    camera->SetClippingRange(0.01 * diagonal, 10.0 * diagonal);
    return emptyLeft;
}

}  // namespace keelson::render
