#include "models/environment/frame_rotation.h"

namespace leme::models {

void FrameRotation::publish(Publisher& p) {
    p.field(
        "FrameRot_U_Vector_J", vector_,
        {.description = "vector to rotate, J2000 (unit of the source)", .kind = FieldKind::Input});
    p.field("FrameRot_U_Attitude_J", attitude_,
            {.description = "attitude quaternion x,y,z,w of the body frame relative to J2000",
             .kind = FieldKind::Input,
             .min = -1.0,
             .max = 1.0});
    p.field("FrameRot_P_Injection_J", injection_,
            {.description = "user vector added to the input before the rotation, J2000",
             .kind = FieldKind::Parameter});
    p.field("FrameRot_Y_Vector_B", rotated_,
            {.description = "input plus injection, in the body frame", .kind = FieldKind::Output});
    p.dependsOn("FrameRot_Y_Vector_B",
                {"FrameRot_U_Vector_J", "FrameRot_U_Attitude_J", "FrameRot_P_Injection_J"});
    p.entryPoint(
        "Step", [this] { step(); }, "rotate the vector into the body frame");
}

void FrameRotation::step() {
    // A set or forced quaternion need not be exactly unit; a zero one has no rotation to mean,
    // so the vector passes unrotated rather than as NaN.
    const double norm = attitude_.norm();
    const Eigen::Quaterniond q =
        norm > 0.0 ? Eigen::Quaterniond(attitude_.coeffs() / norm) : Eigen::Quaterniond::Identity();
    rotated_ = q.conjugate() * (vector_ + injection_);
}

}  // namespace leme::models
