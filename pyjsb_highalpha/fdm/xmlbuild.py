"""Building JSBSim XML with lxml: the element helpers shared by the converters.

Used by ``aircraft/f16ha/generate_aero.py`` and its unsteady-aerodynamics
splice ``aircraft/f16ha/unsteady_design.py`` (and any later converter), so
that every generated file writes numbers, properties and functions the same way.
"""
from __future__ import annotations

from lxml import etree

__all__ = ["fmt", "element", "prop", "value", "function"]


def fmt(x: float, digits: int = 8) -> str:
    """``x`` with ``digits`` significant digits; negative zero written as 0."""
    s = f"{x:.{digits}g}"
    return "0" if s in ("-0", "0") else s


def element(tag: str, *children, text: str | None = None, **attrib) -> etree._Element:
    """``<tag attrib...>text children...</tag>`` (attribute values converted with ``str``)."""
    el = etree.Element(tag, {k: str(v) for k, v in attrib.items()})
    if text is not None:
        el.text = text
    for c in children:
        el.append(c)
    return el


def prop(name: str) -> etree._Element:
    """``<property>name</property>``."""
    return element("property", text=name)


def value(x: float, digits: int = 8) -> etree._Element:
    """``<value>x</value>``."""
    return element("value", text=fmt(x, digits))


def function(name: str, description: str, body) -> etree._Element:
    """``<function name=...>`` with its ``<description>`` and one body element."""
    return element("function", element("description", text=description), body, name=name)
