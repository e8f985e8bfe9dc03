"""Motion plans: centre positions to rotations in place and translations, and back.
"""
from diskplan.motion.motion_plan import (
    ANGLE_ZERO,
    Motion,
    MotionParameterisation,
    apply_motions,
    format_motions,
    motion_parameterisation,
    motion_waypoints,
    motions_from_path,
    normalize_angle,
    total_rotation,
    total_translation,
)

__all__ = ['Motion', 'ANGLE_ZERO', 'normalize_angle', 'motion_waypoints', 'apply_motions', 'motions_from_path', 'total_rotation', 'total_translation', 'format_motions', 'MotionParameterisation', 'motion_parameterisation']
