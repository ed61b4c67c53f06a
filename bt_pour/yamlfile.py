"""Strict YAML for every file bt_pour reads (scenes, trees, skill manifests).

Aliases are refused (no "billion laughs"), nesting and file size are bounded, a key given twice in
one mapping is an error, and a file that is a directory, unreadable or not UTF-8 is reported as
such: every problem is a `YamlFileError` naming the file (and the line, where there is one).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

MAX_DEPTH = 64  # nesting of YAML collections
MAX_FILE_BYTES = 1_000_000


class YamlFileError(ValueError):
    """A YAML file that cannot be read: the file, the line (if known) and why."""

    def __init__(self, file: str, line: int | None, reason: str) -> None:
        self.file, self.line, self.reason = file, line, reason
        super().__init__(f"{file}:{line or '?'}: {reason}")


class StrictLoader(yaml.SafeLoader):
    """Safe YAML loader that refuses aliases, bounds nesting and refuses duplicate keys."""

    def compose_node(self, parent: yaml.Node | None, index: Any) -> yaml.Node | None:
        """Compose one node; an alias (`*x`) is an error, as is nesting deeper than MAX_DEPTH."""
        if self.check_event(yaml.AliasEvent):
            raise yaml.composer.ComposerError(None, None, "YAML aliases are not allowed", self.peek_event().start_mark)
        self._depth = getattr(self, "_depth", 0) + 1
        try:
            if self._depth > MAX_DEPTH:
                raise yaml.composer.ComposerError(
                    None, None, f"nesting deeper than {MAX_DEPTH} levels", self.peek_event().start_mark
                )
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


def strict_mapping(loader: yaml.SafeLoader, node: yaml.MappingNode) -> dict:
    """A mapping whose keys are all different (YAML says they must be; PyYAML keeps the last silently)."""
    seen: set[str] = set()
    for key_node, _ in node.value:
        if isinstance(key_node, yaml.ScalarNode):
            if key_node.value in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"duplicate key {key_node.value!r}", key_node.start_mark
                )
            seen.add(key_node.value)
    return loader.construct_mapping(node, deep=True)


StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, strict_mapping)


def read_text(path: str | Path, what: str = "YAML", max_bytes: int = MAX_FILE_BYTES) -> str:
    """A whole UTF-8 text file of bounded size; YamlFileError for a directory, a missing file or bad bytes."""
    p = Path(path)
    try:
        if p.is_dir():
            raise YamlFileError(str(p), None, f"is a directory, not a {what} file")
        if not p.exists():
            raise YamlFileError(str(p), None, "file not found")
        if not p.is_file():
            raise YamlFileError(str(p), None, f"is not a regular file (a {what} file is expected)")
        if p.stat().st_size > max_bytes:
            raise YamlFileError(str(p), None, f"larger than {max_bytes} bytes")
        with p.open("rb") as f:
            data = f.read(max_bytes + 1)
        if len(data) > max_bytes:
            raise YamlFileError(str(p), None, f"larger than {max_bytes} bytes")
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise YamlFileError(str(p), None, f"not UTF-8 text ({exc.reason} at byte {exc.start})") from None
    except OSError as exc:
        raise YamlFileError(str(p), None, f"cannot read: {exc.strerror or exc}") from None


def parse(text: str, file: str, loader: type[yaml.SafeLoader] = StrictLoader) -> Any:
    """Parse YAML text with a strict loader; YamlFileError names the file and line of the first problem."""
    try:
        return yaml.load(text, Loader=loader)  # noqa: S506 - a SafeLoader subclass
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        problem = getattr(exc, "problem", None) or str(exc)
        raise YamlFileError(file, mark.line + 1 if mark else None, f"invalid YAML: {problem}") from None
    except RecursionError:
        raise YamlFileError(file, None, f"invalid YAML: nesting deeper than {MAX_DEPTH} levels") from None


def read_yaml(path: str | Path, what: str = "YAML", loader: type[yaml.SafeLoader] = StrictLoader) -> Any:
    """Read and parse one YAML file strictly."""
    return parse(read_text(path, what), str(path), loader)
