"""Whose each node is: which robot of a team (or the world), and which task's plan.

Read from the labels the layers write (docs/language.md): a task's place is
``task.<Name>``, of a team's robot ``task.<Robot>.<Name>``; a plan's own places
and transitions start with the task's name (``LeaveGoal.begin``, of a robot
``Keeper.LeaveGoal.begin``); actions and predicates carry the robot after their
kind (``action.Keeper.KickBall``, ``predicate.NOT_Keeper.GKHasBall``), the world's
predicates none. A called task's steps then form a block of their own (place.py
gives each task a column), and each robot's nodes a band of rows of their own
(rank.py stacks them under the world's).

Nodes no task owns by name (an action place, a predicate in the coordinator
layer, ``plan.done``) go with the task of their first neighbour that has one, or
with the robot's first task. One pass over the nodes and one over the arcs.
"""

from __future__ import annotations

from dataclasses import dataclass

from gkdsl.compile.layout.geometry import nodes_of
from gkdsl.net.model import Net

_KINDS = ("predicate.NOT_", "predicate.", "action.", "task.")


@dataclass(frozen=True)
class Owners:
    # 0 for the world, robots from 1 in order; all 0 unless there are two robots or more
    group: dict[str, int]
    task: dict[str, int]  # the task's column within its robot, first task 0


def _split(label: str) -> tuple[str, str]:
    """(kind prefix, the rest) of a label."""
    for kind in _KINDS:
        if label.startswith(kind):
            return kind, label[len(kind):]
    return "", label


def owners(net: Net) -> Owners:
    tasks: dict[tuple[str, str], int] = {}  # (robot or "", task) -> its column
    robots: dict[str, int] = {}
    for p in net.places:
        kind, rest = _split(p.label)
        if kind == "task.":
            robot, _, name = rest.rpartition(".")
            if robot:
                robots.setdefault(robot, len(robots) + 1)
            tasks.setdefault((robot, name), sum(1 for r, _ in tasks if r == robot))
    group: dict[str, int] = {}
    task: dict[str, int] = {}
    for n in nodes_of(net):
        kind, rest = _split(n.label)
        head, _, tail = rest.partition(".")
        robot = head if head in robots and tail else ""
        group[n.id] = robots.get(robot, 0)
        name = rest if kind == "task." and not robot else \
            tail.partition(".")[0] if robot else head
        if kind in ("", "task.") and (robot, name) in tasks:
            task[n.id] = tasks[(robot, name)]
    for a in net.arcs:  # the unowned go with a neighbour's task
        for mine, other in ((a.source, a.target), (a.target, a.source)):
            if mine not in task and other in task and group[mine] == group[other]:
                task[mine] = task[other]
    for node_id in group:
        task.setdefault(node_id, 0)
    if len(set(group.values()) - {0}) < 2:  # one robot (a layer, --robot): nothing to stack
        group = dict.fromkeys(group, 0)
    return Owners(group, task)
