"""Load YAML into plain data while remembering where every value stood.

Schema errors must name file:line:column, so the loader walks PyYAML's node
tree itself instead of using ``safe_load``; it also refuses duplicate mapping
keys, which ``safe_load`` silently collapses (a tag defined twice would
otherwise replace the first without a word).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

Path_ = tuple[str | int, ...]


@dataclass(frozen=True)
class Location:
    file: str
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"


class YamlError(Exception):
    def __init__(self, location: Location, message: str) -> None:
        super().__init__(f"{location}: {message}")
        self.location = location
        self.message = message


@dataclass(frozen=True)
class Document:
    """Plain data plus the location of every mapping value and list item."""

    data: Any
    locations: dict[Path_, Location]
    file: str
    text: str = ""

    def where(self, path: Path_) -> Location:
        """The location of ``path``, or of its nearest ancestor that has one."""
        probe = tuple(path)
        while probe:
            if probe in self.locations:
                return self.locations[probe]
            probe = probe[:-1]
        return self.locations.get((), Location(self.file, 1, 1))


def json_pointer(path: Path_) -> str:
    """``('tags', 'ABCD_Position', 'fields', 0)`` -> ``/tags/ABCD_Position/fields/0``."""
    return "/" + "/".join(str(p) for p in path) if path else "/"


def load(path: Path, display_name: str | None = None) -> Document:
    text = path.read_text(encoding="utf-8")
    return loads(text, display_name or str(path))


def loads(text: str, file: str) -> Document:
    loader = yaml.SafeLoader(text)
    locations: dict[Path_, Location] = {}
    try:
        node = loader.get_single_node()
        if node is None:
            raise YamlError(Location(file, 1, 1), "the file holds no YAML document")
        data = _convert(loader, node, (), locations, file)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark
        line, col = (mark.line + 1, mark.column + 1) if mark else (1, 1)
        raise YamlError(Location(file, line, col), str(exc.problem)) from exc
    finally:
        loader.dispose()
    return Document(data, locations, file, text)


def _loc(node: yaml.Node, file: str) -> Location:
    return Location(file, node.start_mark.line + 1, node.start_mark.column + 1)


def _convert(
    loader: yaml.SafeLoader,
    node: yaml.Node,
    path: Path_,
    locations: dict[Path_, Location],
    file: str,
) -> Any:
    locations[path] = _loc(node, file)
    if isinstance(node, yaml.MappingNode):
        result: dict[Any, Any] = {}
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node, deep=True)
            if not isinstance(key, (str, int)):
                raise YamlError(_loc(key_node, file), "mapping keys must be strings")
            if key in result:
                raise YamlError(_loc(key_node, file), f"duplicate key {key!r} in {json_pointer(path)}")
            result[key] = _convert(loader, value_node, (*path, key), locations, file)
        return result
    if isinstance(node, yaml.SequenceNode):
        return [_convert(loader, item, (*path, index), locations, file) for index, item in enumerate(node.value)]
    return loader.construct_object(node, deep=True)
