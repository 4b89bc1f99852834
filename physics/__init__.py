"""Physics: the pymunk field, ball and robot bodies, gait, necks and the ray-cast camera."""

from physics._validate import SpecError
from physics.camera import Camera, CameraSpec, Detection
from physics.field import FieldSpec, Landmark
from physics.robot import BallSpec, RobotSpec
from physics.world import World, WorldState

__all__ = [
    "BallSpec",
    "Camera",
    "CameraSpec",
    "Detection",
    "FieldSpec",
    "Landmark",
    "RobotSpec",
    "SpecError",
    "World",
    "WorldState",
]
