"""docs/python-api.md, the API reference, is made from the installed
package's signatures and docstrings (and the widget's traits, with their
help): this test renders it and fails when the committed file differs.
``PLATE_SCULPT_REGENERATE=1 cargo xtask test --python`` rewrites it.

Here rather than in tests/python: the widget needs anywidget, which only
this lane's environment has."""

import inspect
import os
import pathlib
import re

import plate_sculpt
import traitlets
from plate_sculpt import Widget

REFERENCE = pathlib.Path(__file__).parents[2] / "docs/python-api.md"
SECTIONS = ("Args", "Attributes", "Returns", "Raises")


def signature(function, skip_self=False):
    """The call's parameters with their defaults (the types are in the .pyi)."""
    parts = []
    star = False
    for p in inspect.signature(function).parameters.values():
        if skip_self and p.name == "self":
            continue
        if p.kind is p.KEYWORD_ONLY and not star:
            parts.append("*")
            star = True
        if p.kind is p.VAR_POSITIONAL:
            parts.append(f"*{p.name}")
            star = True
        elif p.kind is p.VAR_KEYWORD:
            parts.append(f"**{p.name}")
        elif p.default is p.empty:
            parts.append(p.name)
        else:
            parts.append(f"{p.name}={p.default!r}")
    return f"({', '.join(parts)})"


def markdown(doc):
    """A Google-style docstring as Markdown: prose as it is, examples as
    code, each section's entries (``name: what``, continued on deeper
    lines; deeper ``name: what`` lines after an entry that ends in a colon
    are entries one level down) as a list."""
    out = []
    section = None
    example = False
    entry = re.compile(r"(\*{0,2}[\w, ]+):\s*(.*)")
    lines = inspect.cleandoc(doc or "").splitlines()
    for i, line in enumerate(lines):
        heading = line.rstrip(":")
        if line.endswith(":") and heading in SECTIONS:
            section = heading
            out += ["", f"**{section}:**", ""]
            continue
        if line.startswith(">>>") or (example and line.strip()):
            if not example:
                out += ["", "```python"]
                example = True
            out.append(line)
            continue
        if example:
            out += ["```", ""]
            example = False
        if section and not line.strip():
            # A section ends at a blank line followed by prose, not at one
            # between its entries.
            following = next((n for n in lines[i + 1 :] if n.strip()), "")
            if not following.startswith(" "):
                section = None
                out.append("")
            continue
        if section:
            indent = len(line) - len(line.lstrip())
            text = line.strip()
            match = entry.fullmatch(text)
            if indent == 4 and match:
                out.append(f"- `{match[1]}`: {match[2]}")
            elif indent >= 8 and match and out and (out[-1].endswith(":") or out[-1].startswith("  - ")):
                out.append(f"  - `{match[1]}`: {match[2]}")
            elif out and out[-1].lstrip().startswith("- "):
                out[-1] += " " + text
            else:
                out.append(f"- {text}")
            continue
        out.append(line)
    if example:
        out.append("```")
    return re.sub(r"\n{3,}", "\n\n", "\n".join(out)).strip()


def traits(cls):
    """The traits the class itself declares (not anywidget's), in order, as a table."""
    rows = ["| trait | type | what |", "|---|---|---|"]
    for name, trait in vars(cls).items():
        if name.startswith("_") or not isinstance(trait, traitlets.TraitType):
            continue
        what = (trait.help or "").replace("|", "\\|")
        # The first of traitlets' own types it is (a private subclass is
        # named by what it extends).
        kind = next(t for t in type(trait).__mro__ if not t.__name__.startswith("_")).__name__
        rows.append(f"| `{name}` | {kind} | {what} |")
    return "\n".join(rows)


def methods(cls):
    """The public methods the class itself defines, beyond its constructor."""
    return [
        (name, member)
        for name, member in vars(cls).items()
        if callable(member) and not name.startswith("_")
    ]


def render():
    out = [
        "# Python API reference",
        "",
        "<!-- Generated from the package's docstrings by tests/widget/test_api_reference.py;",
        "     PLATE_SCULPT_REGENERATE=1 cargo xtask test --python rewrites it. -->",
        "",
        "The package `plate_sculpt` ([python.md](python.md) has the set-up and a tour;",
        "the type hints are in the wheel's `.pyi` files).",
        "",
        markdown(plate_sculpt.__doc__),
    ]
    names = [n for n in plate_sculpt.__all__ if not inspect.isclass(getattr(plate_sculpt, n))]
    names += [n for n in plate_sculpt.__all__ if inspect.isclass(getattr(plate_sculpt, n))]
    names.append("Widget")
    for name in names:
        obj = getattr(plate_sculpt, name)
        if inspect.isclass(obj):
            out += ["", f"## class `{name}`", "", markdown(obj.__doc__)]
            if issubclass(obj, traitlets.HasTraits):
                out += ["", "**Traits:**", "", traits(obj)]
            for method, member in methods(obj):
                out += ["", f"### `{name}.{method}{signature(member, skip_self=True)}`", "", markdown(member.__doc__)]
        else:
            out += ["", f"## `{name}{signature(obj)}`", "", markdown(obj.__doc__)]
    return re.sub(r"\n{3,}", "\n\n", "\n".join(out)) + "\n"


def test_the_api_reference_is_the_docstrings():
    text = render()
    if os.environ.get("PLATE_SCULPT_REGENERATE"):
        REFERENCE.write_text(text)
    committed = REFERENCE.read_text() if REFERENCE.exists() else ""
    assert committed == text, (
        "docs/python-api.md is stale: PLATE_SCULPT_REGENERATE=1 cargo xtask test --python rewrites it"
    )


def test_the_reference_names_every_public_function_and_the_widgets_traits():
    text = render()
    for name in ("deform(", "solve_exact(", "presets(", "settings(", "class `Deformation`", "class `Widget`", "`boundary`", "Widget.to_png("):
        assert name in text, name
