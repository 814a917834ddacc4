"""The call graph of tasks: strongly connected components, found without recursion.

A chain of sub-task calls thousands deep is valid input to measure (and to
refuse with a positioned GK007 later), so nothing here may recurse per call.
"""

from __future__ import annotations


def components(calls: dict[str, list[str]]) -> dict[str, int]:
    """Tarjan's strongly connected components of the call graph, without recursion
    (a chain of calls thousands deep is valid input to measure)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    component: dict[str, int] = {}
    stack: list[str] = []
    for start in calls:
        if start in index:
            continue
        work = [(start, 0)]
        while work:
            name, i = work.pop()
            if i == 0:
                index[name] = low[name] = len(index)
                stack.append(name)
            if i < len(calls[name]):
                work.append((name, i + 1))
                callee = calls[name][i]
                if callee not in index:
                    work.append((callee, 0))
                elif callee not in component:
                    low[name] = min(low[name], index[callee])
                continue
            if low[name] == index[name]:
                while True:
                    member = stack.pop()
                    component[member] = index[name]
                    if member == name:
                        break
            if work:
                parent = work[-1][0]
                low[parent] = min(low[parent], low[name])
    return component
