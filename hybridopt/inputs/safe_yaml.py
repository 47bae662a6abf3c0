"""Reading a problem file's YAML with resource limits, duplicate-key detection and a line index.

A problem file is small; anything that would make the YAML library slow, deep or huge is refused before it
costs time: the file size, non-UTF-8 or binary content, nesting depth, alias count and the node count after
alias expansion (a "billion laughs" file) are all capped (:mod:`hybridopt.components.limits`). A key given twice in one
mapping is an error naming both lines (PyYAML silently keeps the last one).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from hybridopt.components import limits

_MERGE = "tag:yaml.org,2002:merge"


class YamlInputError(ValueError):
    """Bad YAML content: ``message``, the 1-based ``line`` and the key path where known."""

    def __init__(self, message: str, line: int | None = None, key: str = ""):
        self.message, self.line, self.key = message, line, key
        super().__init__(message)


def _line(mark: Any) -> int | None:
    return mark.line + 1 if mark is not None else None


class _GuardedLoader(yaml.SafeLoader):
    """SafeLoader that counts depth, aliases and nodes while composing (and stops at the caps)."""

    def __init__(self, stream: str):
        super().__init__(stream)
        self._depth = self._aliases = self._nodes = 0

    def compose_node(self, parent: Any, index: Any) -> Any:
        mark = self.peek_event().start_mark
        if self.check_event(yaml.AliasEvent):
            self._aliases += 1
            if self._aliases > limits.MAX_YAML_ALIASES:
                raise YamlInputError(f"more than {limits.MAX_YAML_ALIASES} aliases (*name)", _line(mark))
            return super().compose_node(parent, index)
        self._nodes += 1
        if self._nodes > limits.MAX_YAML_NODES:
            raise YamlInputError(f"more than {limits.MAX_YAML_NODES} YAML nodes; a problem file is small",
                                 _line(mark))
        # the composer recurses per level: stop well before Python's recursion limit
        self._depth += 1
        try:
            if self._depth > limits.MAX_YAML_DEPTH:
                raise YamlInputError(f"nested deeper than {limits.MAX_YAML_DEPTH} levels", _line(mark))
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


def _children(node: yaml.Node) -> list[yaml.Node]:
    if isinstance(node, yaml.MappingNode):
        return [x for kv in node.value for x in kv]
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    return []


def check_expansion(root: yaml.Node) -> None:
    """Refuse a node graph whose alias expansion is recursive, too deep or too large (iteratively, memoised)."""
    size: dict[int, int] = {}
    depth: dict[int, int] = {}
    active: set[int] = set()
    stack: list[tuple[yaml.Node, bool]] = [(root, False)]
    while stack:
        node, done = stack.pop()
        key = id(node)
        if done:
            kids = _children(node)
            size[key] = 1 + sum(size[id(c)] for c in kids)
            depth[key] = 1 + max((depth[id(c)] for c in kids), default=0)
            active.discard(key)
            if size[key] > limits.MAX_YAML_NODES:
                raise YamlInputError(f"aliases expand to more than {limits.MAX_YAML_NODES} YAML nodes",
                                     _line(node.start_mark))
            if depth[key] > limits.MAX_YAML_DEPTH:
                raise YamlInputError(f"aliases nest deeper than {limits.MAX_YAML_DEPTH} levels",
                                     _line(node.start_mark))
            continue
        if key in size:
            continue
        if key in active:
            raise YamlInputError("recursive alias (a collection that contains itself)", _line(node.start_mark))
        active.add(key)
        stack.append((node, True))
        stack.extend((c, False) for c in _children(node) if id(c) not in size)


def read_text(path: Path) -> str:
    """The file's text: refused if it cannot be read, is above the size cap, binary or not UTF-8."""
    try:
        with path.open("rb") as f:
            raw = f.read(limits.MAX_FILE_BYTES + 1)
    except OSError as e:
        raise YamlInputError(f"cannot read the file ({e.strerror or e})") from None
    if len(raw) > limits.MAX_FILE_BYTES:
        raise YamlInputError(f"larger than {limits.MAX_FILE_BYTES // 1024} KiB; a problem file is a few KiB")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        line = raw[: e.start].count(b"\n") + 1
        raise YamlInputError(f"not a text file: byte {e.start} is not UTF-8; allowed: UTF-8 YAML text",
                             line) from None
    if "\x00" in text:
        line = text[: text.index("\x00")].count("\n") + 1
        raise YamlInputError("not a text file: it contains NUL bytes; allowed: UTF-8 YAML text", line)
    return text


def check_flow_depth(text: str) -> None:
    """Refuse flow collections (``[[[...``, ``{{{...``) nested deeper than the cap, before the YAML scanner
    sees them: PyYAML's scanner is quadratic in the flow depth (it rechecks one possible key per level)."""
    depth = 0
    for n, line in enumerate(text.splitlines(), 1):
        code = line.split(" #", 1)[0] if not line.lstrip().startswith("#") else ""
        for ch in code:
            if ch in "[{":
                depth += 1
                if depth > limits.MAX_YAML_DEPTH:
                    raise YamlInputError(f"nested deeper than {limits.MAX_YAML_DEPTH} levels", n)
            elif ch in "]}":
                depth = max(depth - 1, 0)


def load(text: str) -> tuple[Any, yaml.Node | None]:
    """The data of one YAML document and its node graph (for line numbers); raises :class:`YamlInputError`."""
    check_flow_depth(text)
    loader = _GuardedLoader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return None, None
        check_expansion(node)
        return loader.construct_document(node), node
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        raise YamlInputError(f"malformed YAML: {getattr(e, 'problem', None) or e}", _line(mark)) from None
    finally:
        loader.dispose()


def _key_text(key: yaml.Node) -> str:
    return str(key.value) if isinstance(key, yaml.ScalarNode) else f"<{key.id} key>"


def line_index(node: yaml.Node | None) -> dict[str, int]:
    """Line (1-based) of every key path (``design.battery_mass``, ``mission[2].cruise``) of a checked graph.

    Raises :class:`YamlInputError` on a key repeated in one mapping (PyYAML would keep the last silently),
    naming its path and both lines.
    """
    out: dict[str, int] = {}
    stack: list[tuple[yaml.Node, str]] = [(node, "")] if node is not None else []
    while stack:
        n, prefix = stack.pop()
        if isinstance(n, yaml.MappingNode):
            seen: dict[tuple[str, str], int] = {}
            for k, v in n.value:
                path = f"{prefix}.{_key_text(k)}" if prefix else _key_text(k)
                line = k.start_mark.line + 1
                if isinstance(k, yaml.ScalarNode) and k.tag != _MERGE:
                    if (k.tag, k.value) in seen:
                        raise YamlInputError(f"duplicate key (lines {seen[k.tag, k.value]} and {line}); each key "
                                             "may appear once per mapping", line, path)
                    seen[k.tag, k.value] = line
                out.setdefault(path, line)
                stack.append((v, path))
        elif isinstance(n, yaml.SequenceNode):
            for i, v in enumerate(n.value):
                path = f"{prefix}[{i}]"
                out.setdefault(path, v.start_mark.line + 1)
                stack.append((v, path))
    return out
