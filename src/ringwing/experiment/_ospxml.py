"""The XML of Open Source Physics ``XMLControl`` files (Tracker's ``.trk``), read and written.

The format, as ``org.opensourcephysics.controls.XMLControlElement`` and
``XMLPropertyElement`` (OpenSourcePhysics/osp) write it: an ``<object
class="...">`` holds ``<property name="..." type="...">`` elements of type
``int``, ``double``, ``boolean``, ``string`` (text, possibly CDATA),
``object`` (one nested ``<object>``, or the text ``null``), ``collection``
(``item`` properties) and ``array``.  An array lists only its non-null
elements as properties named ``[i]`` (the length is the last index plus
one; a trailing null element is written as ``[n]`` with text ``null``), or,
for primitive arrays, one ``array`` property holding ``{a,b,c}``.

Tracker's own reader is line based (``XMLControlElement.readProperty``), so
the writer keeps its layout: one element per line, four spaces per level, a
nested ``<object>`` on the line after its property at the same indentation.
"""

from __future__ import annotations

import io
import math
import xml.sax
import xml.sax.handler
from dataclasses import dataclass, field
from decimal import Decimal

import defusedxml
import defusedxml.expatreader


@dataclass
class Node:
    """An XML element with the line it starts on (for error messages)."""

    tag: str
    attrs: dict
    line: int
    children: list = field(default_factory=list)
    text: str = ""


#: Deepest element nesting read: Tracker's projects nest about ten levels (a track's frame data in
#: the track list of the panel); deeper documents are refused before they are decoded.
MAX_DEPTH = 100
#: Longest array read (Tracker's arrays are indexed by frame: ten million frames are 46 hours at
#: 60 frames per second); a larger index would make a list of that length.
MAX_ARRAY_LENGTH = 10_000_000


class _Builder(xml.sax.handler.ContentHandler):
    """SAX events into :class:`Node` elements; text is gathered in pieces and joined once (linear)."""

    def __init__(self, source: str):
        super().__init__()
        self.source = source
        self.stack: list[tuple[Node, list[str]]] = []
        self.root: list[Node] = []
        self.locator = None

    def setDocumentLocator(self, locator):
        self.locator = locator

    def startElement(self, name, attrs):
        line = self.locator.getLineNumber() if self.locator else 0
        if len(self.stack) >= MAX_DEPTH:
            raise ValueError(
                f"{self.source}: line {line}: elements nested more than {MAX_DEPTH} deep; a Tracker "
                "project nests about ten"
            )
        node = Node(name, dict(attrs.items()), line)
        (self.stack[-1][0].children if self.stack else self.root).append(node)
        self.stack.append((node, []))

    def endElement(self, name):
        node, pieces = self.stack.pop()
        node.text = "".join(pieces)

    def characters(self, content):
        if self.stack:
            self.stack[-1][1].append(content)


def parse(data: bytes, source: str) -> Node:
    """Parse XML bytes into :class:`Node` elements, with line numbers.

    The parser is expat behind ``defusedxml`` (https://github.com/tiran/defusedxml): an entity
    declaration (the "billion laughs", whose nested entities expand to gigabytes) and an external
    entity or DTD (a file or URL the document pulls in) are refused, not expanded; Tracker writes
    neither.

    Raises
    ------
    ValueError
        ``"<source>: malformed XML at line L, column C: <reason>"``, or a refused entity or
        nesting deeper than :data:`MAX_DEPTH`, naming the file.
    """
    builder = _Builder(source)
    parser = defusedxml.expatreader.create_parser()
    parser.setContentHandler(builder)
    try:
        parser.parse(io.BytesIO(data))
    except LookupError as error:  # the declaration names an encoding Python does not know
        raise ValueError(
            f"{source}: line 1: the XML declaration names an unknown encoding ({error})"
        ) from None
    except xml.sax.SAXParseException as error:
        raise ValueError(
            f"{source}: malformed XML at line {error.getLineNumber()}, column "
            f"{error.getColumnNumber() + 1}: {error.getMessage()}"
        ) from None
    except defusedxml.EntitiesForbidden as error:
        raise ValueError(
            f"{source}: line {_line(parser)}: the document declares the entity {error.name!r}; entity "
            "declarations are refused (they can expand to gigabytes), and Tracker writes none"
        ) from None
    except (defusedxml.ExternalReferenceForbidden, defusedxml.DTDForbidden) as error:
        raise ValueError(
            f"{source}: line {_line(parser)}: the document refers to an external file or URL "
            f"({error.sysid!r}); external references are refused, and Tracker writes none"
        ) from None
    if not builder.root:
        raise ValueError(f"{source}: no XML element found")
    return builder.root[0]


def _line(parser) -> int:
    try:
        return parser.getLineNumber()
    except Exception:
        return 0


@dataclass
class OspObject:
    """A decoded ``<object class=...>``: its class, its properties in file order, its line."""

    cls: str
    props: dict
    line: int
    path: str

    def get(self, name, default=None):
        return self.props.get(name, default)

    def where(self, name: str | None = None) -> str:
        """``"element <path>/<name> (line L)"`` for error messages."""
        path = self.path if name is None else f"{self.path}/{name}"
        return f"element {path} (line {self.line})"


def decode_object(node: Node, source: str, path: str = "") -> OspObject:
    """Decode an ``<object>`` element and everything below it.

    Raises
    ------
    ValueError
        Naming the file, the element path and line, for a value its type cannot hold.
    """
    if node.tag != "object" or "class" not in node.attrs:
        raise ValueError(f"{source}: line {node.line}: expected <object class=...>, found <{node.tag}>")
    path = path or node.attrs["class"].rsplit(".", 1)[-1]
    props = {}
    for child in node.children:
        if child.tag != "property":
            continue
        name = child.attrs.get("name")
        if name is None:
            raise ValueError(f"{source}: line {child.line}: <property> without a name in {path}")
        props[name] = _decode_property(child, source, f"{path}/{name}")
    return OspObject(node.attrs["class"], props, node.line, path)


def _decode_property(node: Node, source: str, path: str):
    kind = node.attrs.get("type")
    text = node.text.strip()
    where = f"{source}: element {path} (line {node.line})"
    if kind in ("int", "double"):
        try:
            return int(text) if kind == "int" else float(text)
        except ValueError:
            raise ValueError(f"{where}: {text!r} is not a valid {kind}") from None
    if kind == "boolean":
        return text == "true"  # XMLControlElement.getBoolean: anything but "true" is false
    if kind == "string":
        return node.text  # expat already removed any CDATA wrapper
    if kind == "object":
        objects = [c for c in node.children if c.tag == "object"]
        if not objects:
            if text == "null":
                return None
            raise ValueError(f"{where}: an object property holds neither <object> nor null")
        return decode_object(objects[0], source, path)
    if kind == "collection":
        return [
            _decode_property(c, source, f"{path}/item[{i}]")
            for i, c in enumerate(c for c in node.children if c.tag == "property")
        ]
    if kind == "array":
        children = [c for c in node.children if c.tag == "property"]
        if not children:
            return []
        if children[0].attrs.get("name") == "array":
            return _compact_array(children[0].text.strip(), where)
        values: dict[int, object] = {}
        for child in children:
            name = child.attrs.get("name", "")
            if not (name.startswith("[") and name.endswith("]") and name[1:-1].isdigit()):
                raise ValueError(
                    f"{source}: element {path}/{name} (line {child.line}): array element names must be [i]"
                )
            index = int(name[1:-1])
            if index in values:  # Tracker writes each element once: a second one would overwrite the first
                raise ValueError(
                    f"{source}: element {path}/{name} (line {child.line}): array element {name} is given "
                    "twice; each element (a frame's mark) may appear once"
                )
            values[index] = _decode_property(child, source, f"{path}/{name}")
        # XMLControlElement.arrayValue: the length is the last listed index plus one
        length = int(children[-1].attrs["name"][1:-1]) + 1
        if length > MAX_ARRAY_LENGTH or max(values) >= length:
            raise ValueError(
                f"{source}: element {path}/{children[-1].attrs['name']} (line {children[-1].line}): the "
                f"array's elements must be listed in order and it may hold up to {MAX_ARRAY_LENGTH:,}"
            )
        return [values.get(i) for i in range(length)]
    raise ValueError(f"{where}: unknown property type {kind!r}")


def _compact_array(text: str, where: str) -> list:
    if not (text.startswith("{") and text.endswith("}")):
        raise ValueError(f"{where}: compact array {text[:40]!r} must be written {{a,b,...}}")
    inner = text[1:-1].strip()
    if not inner:
        return []
    if "{" in inner:
        raise ValueError(f"{where}: nested compact arrays are not read")
    out = []
    for item in inner.split(","):
        item = item.strip()
        if item in ("true", "false"):
            out.append(item == "true")
            continue
        try:
            out.append(int(item) if item.lstrip("-").isdigit() else float(item))
        except ValueError:
            raise ValueError(f"{where}: compact array element {item!r} is not a number") from None
    return out


# ------------------------------------------------------------------ writing


def java_double(value: float) -> str:
    """``value`` as Java's ``Double.toString`` writes it (``0.5``, ``1.0E-4``, ``1.0E7``).

    Java writes the shortest decimal that reads back to the same double, as
    Python's ``repr`` does; only the layout differs: plain decimals for
    1e-3 <= |x| < 1e7 (always with a fractional digit), otherwise
    ``d.dddE<exp>``.
    """
    value = float(value)
    if math.isnan(value):
        return "NaN"
    if math.isinf(value):
        return "Infinity" if value > 0 else "-Infinity"
    if value == 0.0:
        return "-0.0" if math.copysign(1.0, value) < 0 else "0.0"
    sign = "-" if value < 0 else ""
    digits_tuple = Decimal(repr(abs(value))).as_tuple()
    digits = "".join(str(d) for d in digits_tuple.digits).rstrip("0") or "0"
    exponent = len(digits_tuple.digits) + digits_tuple.exponent - 1  # of the leading digit
    if 1e-3 <= abs(value) < 1e7:
        if exponent >= 0:
            whole = digits[: exponent + 1].ljust(exponent + 1, "0")
            fraction = digits[exponent + 1 :] or "0"
        else:
            whole, fraction = "0", "0" * (-exponent - 1) + digits
        return f"{sign}{whole}.{fraction}"
    return f"{sign}{digits[0]}.{digits[1:] or '0'}E{exponent}"


def _string(text: str) -> str:
    # XMLPropertyElement wraps strings that need it in CDATA instead of escaping: Tracker's
    # line-based reader does not decode entities
    if any(c in text for c in "<>&'\""):
        if "]]>" in text:
            raise ValueError(f"string {text[:40]!r} cannot be written: it contains ']]>'")
        return f"<![CDATA[{text}]]>"
    return text


class Writer:
    """Lines of an XMLControl document in Tracker's layout (see the module docstring)."""

    INDENT = 4

    def __init__(self, root_class: str):
        self.lines = ['<?xml version="1.0" encoding="UTF-8"?>', f'<object class="{root_class}">']
        self.level = 1

    def _pad(self) -> str:
        return " " * (self.INDENT * self.level)

    def value(self, name: str, kind: str, value) -> None:
        if kind == "double":
            text = java_double(value)
        elif kind == "boolean":
            text = "true" if value else "false"
        elif kind == "int":
            text = str(int(value))
        else:
            text = _string(str(value))
        self.lines.append(f'{self._pad()}<property name="{name}" type="{kind}">{text}</property>')

    def open_object(self, name: str, cls: str) -> None:
        self.lines.append(f'{self._pad()}<property name="{name}" type="object">')
        self.lines.append(f'{self._pad()}<object class="{cls}">')
        self.level += 1

    def close_object(self) -> None:
        self.level -= 1
        self.lines.append(f"{self._pad()}</object>")
        self.lines.append(f"{self._pad()}</property>")

    def open_container(self, name: str, kind: str, cls: str) -> None:
        self.lines.append(f'{self._pad()}<property name="{name}" type="{kind}" class="{cls}">')
        self.level += 1

    def close_container(self) -> None:
        self.level -= 1
        self.lines.append(f"{self._pad()}</property>")

    def empty_array(self, name: str, cls: str) -> None:
        self.lines.append(f'{self._pad()}<property name="{name}" type="array" class="{cls}"/>')

    def text(self) -> str:
        return "\n".join([*self.lines, "</object>", ""])
