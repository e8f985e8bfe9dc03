"""Motion plans: centre positions to rotations in place and translations, and back.
"""

from diskplan.motion.motion_plan import Motion, ANGLE_ZERO, normalize_angle, motion_waypoints, apply_motions, motions_from_path, total_rotation, total_translation, format_motions, MotionParameterisation, motion_parameterisation

__all__ = ["Motion", "ANGLE_ZERO", "normalize_angle", "motion_waypoints", "apply_motions", "motions_from_path", "total_rotation", "total_translation", "format_motions", "MotionParameterisation", "motion_parameterisation"]
