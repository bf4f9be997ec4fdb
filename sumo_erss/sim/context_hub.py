"""ContextMode.ONE's one context subscription, the *hub* (docs/performance.md): the
first observer on the network holds a context subscription whose radius covers every
observer's circle; each observer's own context is cut out of its result
(:mod:`.context_union`). The hub is renewed when its radius no longer covers them, and
another observer becomes the hub when it leaves. SUMO's API is the backend's, handed in
(only :mod:`.backend` imports libsumo or traci)."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from types import ModuleType
from typing import Any

from sumo_erss.sim.context_union import Position3, needed_radius_m, union_of_contexts
from sumo_erss.sim.sumo_types import SumoError


class ContextHub:
    """The observers' one context subscription; ``observers`` (id -> radius, m, in the
    order they were observed) is the backend's, read as it changes."""

    def __init__(
        self,
        api: ModuleType,
        tc: ModuleType,
        variables: list[int],
        observers: Mapping[str, float],
        call: Callable[..., Any],
    ) -> None:
        self.api = api
        self.tc = tc
        self.variables = variables
        self.observers = observers
        self.call = call  # (a SUMO call, its error a SumoError naming what was called)
        self.hub: str | None = None  # the observer holding the subscription
        self.radius_m = 0.0  # the subscription's radius
        self._last_centre: dict[str, Position3] = {}

    def arrived(self, vid: str) -> None:
        """``vid`` left the network (SUMO ended its subscriptions)."""
        self._last_centre.pop(vid, None)
        if vid == self.hub:
            self.hub = None

    #: the hub's radius beyond what covers every observer now, m: observers drift apart
    #: by a few m per step, so the subscription is renewed every few dozen steps at most
    MARGIN_M = 50.0
    #: the covered radius stays this far inside the hub's: the triangle inequality that
    #: puts each observer's circle inside the hub's holds for the exact distances, not
    #: necessarily for their rounded doubles, m
    SLACK_M = 1.0

    def contexts(self) -> dict[str, dict[int, Any]]:
        """Every observer's context, from the hub's context subscription alone
        (sim/context_union.py), renewed at once when its radius no longer covers them."""
        api, pos = self.api, self.tc.VAR_POSITION3D
        observers = self.observers
        for _ in range(2):
            if self.hub is None:
                self.subscribe(self._centres({}))
            hub = self.hub
            if hub is None:
                return {}
            # by id, as SUMO orders a context (TraCI's client merges a renewed
            # subscription's answer into the dict it holds, new vehicles last)
            found = dict(sorted(api.vehicle.getContextSubscriptionResults(hub).items()))
            positions: dict[str, Position3] = {vid: r[pos] for vid, r in found.items()}
            centres = self._centres(positions)
            if hub not in centres:
                self.drop()  # off the network: another observer is the hub
                continue
            need = needed_radius_m(centres[hub], observers, centres)
            radius = self.radius_m
            if need <= radius - self.SLACK_M and need + 2.0 * self.MARGIN_M >= radius:
                return union_of_contexts(found, positions, observers, centres)
            self.drop()
            self.subscribe(centres)
        raise SumoError("the observers' context subscription could not cover them")

    def _centres(self, positions: Mapping[str, Position3]) -> dict[str, Position3]:
        """Every observer's position, m: from the hub's context, else asked of SUMO (an
        observer driven off the lanes is in no context, its own included, yet SUMO
        searches around where it is). When SUMO reports no position (a vehicle held off
        the network after moveToXY), its search still centres on the last position it
        had, as here; one never inserted yet has none, and no context."""
        api, out = self.api, {}
        invalid = self.tc.INVALID_DOUBLE_VALUE
        for vid in self.observers:
            at = positions.get(vid)
            if at is None:
                p = tuple(api.vehicle.getPosition3D(vid))  # (x, y) only when invalid
                if len(p) == 3 and invalid not in p[:2]:
                    at = (float(p[0]), float(p[1]), float(p[2]))
                else:
                    at = self._last_centre.get(vid)
            if at is not None:
                out[vid] = self._last_centre[vid] = at
        return out

    def subscribe(self, centres: Mapping[str, Position3]) -> None:
        """The first observer on the network becomes the hub, with a radius that covers
        every observer's circle (SUMO evaluates a new subscription at once)."""
        hub = next((vid for vid in self.observers if vid in centres), None)
        if hub is None:
            return
        radius = needed_radius_m(centres[hub], self.observers, centres) + self.MARGIN_M
        self.call(
            f"subscribeContext {hub}",
            self.api.vehicle.subscribeContext,
            hub,
            self.tc.CMD_GET_VEHICLE_VARIABLE,
            radius,
            self.variables,
        )
        self.hub, self.radius_m = hub, radius

    def drop(self) -> None:
        if self.hub is not None:
            self.call(
                f"unsubscribeContext {self.hub}",
                self.api.vehicle.unsubscribeContext,
                self.hub,
                self.tc.CMD_GET_VEHICLE_VARIABLE,
                self.radius_m,
            )
        self.hub = None
