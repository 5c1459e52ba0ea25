"""Aircraft descriptions for the Python side: :class:`AircraftSpec`, read from the aircraft XML."""
from pyjsb_highalpha.aircraft.spec import AircraftSpec, ChuteAttachment, FlapSchedule, Surface

__all__ = ["AircraftSpec", "Surface", "FlapSchedule", "ChuteAttachment"]
