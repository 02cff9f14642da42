from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="Pump")


@_attrs_define
class Pump:
    """`vehicle.pump` as sent.

    Attributes:
        pwm_max (int): PWM (µs, above `pwm_min`, at most 2500) at which the pump delivers `max_flow_l_min`.
        pwm_min (int): PWM (µs, 500–2500) at which the pump delivers no flow: written where the sprayer goes off.
        servo (int): The pump's servo output (1–32: ArduPilot's `SERVOn`), set with `SERVOn_FUNCTION` = 0
            (disabled) so that `DO_SET_SERVO` drives it.
    """

    pwm_max: int
    pwm_min: int
    servo: int

    def to_dict(self) -> dict[str, Any]:
        pwm_max = self.pwm_max

        pwm_min = self.pwm_min

        servo = self.servo

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "pwm_max": pwm_max,
                "pwm_min": pwm_min,
                "servo": servo,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        pwm_max = d.pop("pwm_max")

        pwm_min = d.pop("pwm_min")

        servo = d.pop("servo")

        pump = cls(
            pwm_max=pwm_max,
            pwm_min=pwm_min,
            servo=servo,
        )

        return pump
