#include "solver/meshMotion/MeshMotionSettings.h"

namespace keelson {

const char* toString(MeshMotionSettings::Mode mode)
{
    switch (mode) {
        case MeshMotionSettings::Mode::Laplacian:
            return "laplacian";
        case MeshMotionSettings::Mode::SolidBody:
            return "solidBody";
        case MeshMotionSettings::Mode::InnerRegion:
            return "innerRegion";
    }
    return "unknown";
}

const char* toString(MeshMotionSettings::Diffusivity diffusivity)
{
    switch (diffusivity) {
        case MeshMotionSettings::Diffusivity::Uniform:
            return "uniform";
        case MeshMotionSettings::Diffusivity::InverseDistance:
            return "inverseDistance";
        case MeshMotionSettings::Diffusivity::QuadraticInverseDistance:
            return "quadraticInverseDistance";
    }
    return "unknown";
}

std::optional<MeshMotionSettings::Mode> meshMotionModeFromString(const std::string& name)
{
    for (auto mode : {MeshMotionSettings::Mode::Laplacian, MeshMotionSettings::Mode::SolidBody,
                      MeshMotionSettings::Mode::InnerRegion}) {
        if (name == toString(mode)) return mode;
    }
    return std::nullopt;
}

std::optional<MeshMotionSettings::Diffusivity> motionDiffusivityFromString(const std::string& name)
{
    for (auto d : {MeshMotionSettings::Diffusivity::Uniform,
                   MeshMotionSettings::Diffusivity::InverseDistance,
                   MeshMotionSettings::Diffusivity::QuadraticInverseDistance}) {
        if (name == toString(d)) return d;
    }
    return std::nullopt;
}

}  // namespace keelson
