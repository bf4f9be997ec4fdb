"""The package's vehicle types (``routes/vtypes.add.xml``) for a scenario whose own files
may define some of them already: SUMO refuses a vType id loaded twice ("Another vehicle
type (or distribution) with the id ... exists"), so only the missing ones are added."""

from __future__ import annotations

import hashlib
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Sequence
from pathlib import Path

from sumo_erss.errors import InputError
from sumo_erss.scenario.catalogue import data_dir

_TYPE_TAGS = ("vType", "vTypeDistribution")


def _local(tag: str) -> str:
    return tag.rsplit("}", 1)[-1]


def _ids(element: ET.Element) -> set[str]:
    """The vType / vTypeDistribution ids ``element`` defines (itself and inside it)."""
    return {
        str(el.get("id"))
        for el in element.iter()
        if _local(el.tag) in _TYPE_TAGS and el.get("id") is not None
    }


def defined_type_ids(files: Iterable[Path]) -> set[str]:
    """Every vType and vTypeDistribution id the route / additional ``files`` define."""
    out: set[str] = set()
    for f in files:
        try:
            out |= _ids(ET.parse(f).getroot())
        except ET.ParseError as exc:
            raise InputError(f"{f}: not well-formed XML ({exc})") from None
        except OSError as exc:
            raise InputError(f"{f}: cannot be read ({exc.strerror})") from None
    return out


def package_vtypes() -> Path:
    """The package's vehicle types file."""
    return data_dir("routes") / "vtypes.add.xml"


def vtypes_for(files: Sequence[Path]) -> tuple[Path, ...]:
    """The additional file(s) with the package's vehicle types that ``files`` (the
    scenario's own route and additional files) do not define: the package's file itself
    if they define none of them (or nothing if they load it already), else a file in the
    temporary folder with the missing ones only (a type whose id, or the id of a type in
    its distribution, is taken is left out: the scenario's own definition wins)."""
    ours = package_vtypes()
    resolved = {Path(f).resolve() for f in files}
    if ours.resolve() in resolved:
        return ()
    taken = defined_type_ids(files)
    root = ET.parse(ours).getroot()
    kept = [el for el in root if _local(el.tag) in _TYPE_TAGS and not _ids(el) & taken]
    if len(kept) == sum(1 for el in root if _local(el.tag) in _TYPE_TAGS):
        return (ours,)
    if not kept:
        return ()
    body = "\n".join(ET.tostring(el, encoding="unicode").strip() for el in kept)
    text = (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        f"<!-- sumo-erss: the types of {ours.name} the scenario's files do not define -->\n"
        f"<additional>\n{body}\n</additional>\n"
    )
    digest = hashlib.sha256(text.encode()).hexdigest()[:16]
    folder = Path(tempfile.gettempdir()) / "sumo-erss-vtypes"
    folder.mkdir(exist_ok=True)
    path = folder / f"{digest}.add.xml"
    if not path.is_file():
        tmp = path.with_suffix(f".{digest}.tmp")
        tmp.write_text(text, encoding="utf-8")
        tmp.replace(path)
    return (path,)
