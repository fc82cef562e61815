#include "io/geometry/GeometryImportOptions.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace keelson {

namespace {

std::string lowercase(std::string text)
{
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

}  // namespace

Scalar metresPer(LengthUnit unit)
{
    switch (unit) {
        case LengthUnit::Millimetre:
            return 1e-3;
        case LengthUnit::Centimetre:
            return 1e-2;
        case LengthUnit::Metre:
            return 1.0;
        case LengthUnit::Inch:
            return 0.0254;  // exact by definition (1959)
        case LengthUnit::Foot:
            return 0.3048;
    }
    return 1.0;
}

const char* toString(LengthUnit unit)
{
    switch (unit) {
        case LengthUnit::Millimetre:
            return "mm";
        case LengthUnit::Centimetre:
            return "cm";
        case LengthUnit::Metre:
            return "m";
        case LengthUnit::Inch:
            return "in";
        case LengthUnit::Foot:
            return "ft";
    }
    return "m";
}

std::optional<LengthUnit> lengthUnitFromString(const std::string& text)
{
    const std::string t = lowercase(text);
    if (t == "mm" || t == "millimetre" || t == "millimeter" || t == "millimetres" ||
        t == "millimeters") {
        return LengthUnit::Millimetre;
    }
    if (t == "cm" || t == "centimetre" || t == "centimeter" || t == "centimetres" ||
        t == "centimeters") {
        return LengthUnit::Centimetre;
    }
    if (t == "m" || t == "metre" || t == "meter" || t == "metres" || t == "meters") {
        return LengthUnit::Metre;
    }
    if (t == "in" || t == "inch" || t == "inches") {
        return LengthUnit::Inch;
    }
    if (t == "ft" || t == "foot" || t == "feet") {
        return LengthUnit::Foot;
    }
    return std::nullopt;
}

Vec3 axisVector(Axis axis)
{
    switch (axis) {
        case Axis::PlusX:
            return Vec3::UnitX();
        case Axis::MinusX:
            return -Vec3::UnitX();
        case Axis::PlusY:
            return Vec3::UnitY();
        case Axis::MinusY:
            return -Vec3::UnitY();
        case Axis::PlusZ:
            return Vec3::UnitZ();
        case Axis::MinusZ:
            return -Vec3::UnitZ();
    }
    return Vec3::UnitX();
}

const char* toString(Axis axis)
{
    switch (axis) {
        case Axis::PlusX:
            return "+x";
        case Axis::MinusX:
            return "-x";
        case Axis::PlusY:
            return "+y";
        case Axis::MinusY:
            return "-y";
        case Axis::PlusZ:
            return "+z";
        case Axis::MinusZ:
            return "-z";
    }
    return "+x";
}

std::optional<Axis> axisFromString(const std::string& text)
{
    std::string t = lowercase(text);
    bool negative = false;
    if (!t.empty() && (t.front() == '+' || t.front() == '-')) {
        negative = t.front() == '-';
        t.erase(t.begin());
    }
    if (t == "x") {
        return negative ? Axis::MinusX : Axis::PlusX;
    }
    if (t == "y") {
        return negative ? Axis::MinusY : Axis::PlusY;
    }
    if (t == "z") {
        return negative ? Axis::MinusZ : Axis::PlusZ;
    }
    return std::nullopt;
}

Tensor3 AxisConvention::toKeelson() const
{
    const Vec3 f = axisVector(forward);
    const Vec3 u = axisVector(up);
    if (f.dot(u) != 0.0) {
        throw std::invalid_argument(std::string("axis convention: forward (") + toString(forward) +
                                    ") and up (" + toString(up) +
                                    ") must be different, perpendicular axes");
    }
    Tensor3 a;
    a.row(0) = f.transpose();
    a.row(1) = u.cross(f).transpose();  // Keelson y = z × x (port)
    a.row(2) = u.transpose();
    return a;
}

}  // namespace keelson
