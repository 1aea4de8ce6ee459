# core: the kinematics, statics and elastic math, header-only templates on the scalar (Eigen only).
hexapod_layer(core PUBLIC Eigen3::Eigen)
