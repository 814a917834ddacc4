"""``read_pnml``: read a file, parse its XML, and hand its one net to the ISO or the PIPE reader.

Both dialects end up in the same model, so everything after this package is
indifferent to where a net came from.
"""

from __future__ import annotations

from pathlib import Path

from gkdsl.net.model import Net
from gkdsl.net.pnml.iso import ISO_NAMESPACE, read_iso
from gkdsl.net.pnml.pipe import read_pipe
from gkdsl.net.pnml.values import bad
from gkdsl.net.pnml.xmltree import Element, parse_xml
from gkdsl.source.files import MAX_PNML_BYTES, read_capped


def read_pnml(path: str | Path, data: bytes | None = None) -> Net:
    """Read an ISO 15909-2 P/T net or a PIPE file; GK001 if unreadable, GK502 if bad.

    ``data``: the file's bytes when the caller has read them already. Otherwise
    the file is read as untrusted input: a regular file of bounded size, never
    a FIFO or a device (gkdsl.source.files)."""
    file = str(path)
    if data is None:
        data = read_capped(Path(path), MAX_PNML_BYTES, what="PNML file")
    root = parse_xml(data, file)
    if root.tag != "pnml":
        raise bad(f"root element is <{root.tag}>, not <pnml>: this is not a PNML file", root)
    net = _single_net(root)
    if root.namespace == ISO_NAMESPACE or (not root.namespace and net.child("page") is not None):
        # A namespace-less file with pages is ISO PNML written by a careless tool; PIPE
        # never writes pages, so this guess cannot take a PIPE file for an ISO one.
        return read_iso(net, file)
    if not root.namespace:
        return read_pipe(net, file)
    raise bad(
        f"unknown PNML dialect (namespace '{root.namespace}'); gkdsl reads ISO PNML "
        f"({ISO_NAMESPACE}) and PIPE's namespace-less <pnml>",
        root,
    )


def _single_net(root: Element) -> Element:
    nets = list(root.all("net"))
    if not nets:
        raise bad("<pnml> holds no <net>", root)
    if len(nets) > 1:
        raise bad("the file holds more than one <net>; gkdsl reads one net per file", nets[1])
    return nets[0]
