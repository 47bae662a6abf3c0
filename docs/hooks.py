"""MkDocs hook: the problem-file reference page generated at build time from the one schema
(:func:`hybridopt.inputs.schema_doc.markdown`), so the site cannot drift from what the loader accepts."""

from __future__ import annotations

from typing import Any

from mkdocs.structure.files import File, Files


def on_files(files: Files, config: Any) -> Files:
    from hybridopt.inputs.schema_doc import markdown

    files.append(File.generated(config, "reference/problem-file.md", content=markdown()))
    return files
