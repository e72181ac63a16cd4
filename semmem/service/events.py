"""The service's event stream: what happens to the memory, for every client that listens.

An event is ``(id, kind, data)``: ``scene`` (the scene graph changed: its revision and
objects), ``question`` (a run waits for an answer), ``answered`` (it got one, or gave up),
``run`` (an instruction ended: its result), ``learned`` (knowledge was learned or forgotten).
Publishing never blocks: each subscriber has a bounded queue, and one that falls behind loses
its oldest events and is told how many (an event ``lagged``).
"""

from __future__ import annotations

import asyncio
import collections
import itertools
import threading
from dataclasses import dataclass
from typing import Any

MAX_QUEUED = 1000


@dataclass(frozen=True)
class Event:
    id: int
    kind: str
    data: Any


class Subscription:
    """One listener's events, read by one coroutine on ``loop``."""

    def __init__(self, loop: asyncio.AbstractEventLoop, max_queued: int = MAX_QUEUED) -> None:
        self._loop = loop
        self._events: collections.deque[Event] = collections.deque()
        self._max = max_queued
        self._wake = asyncio.Event()
        self._lock = threading.Lock()
        self.dropped = 0
        self.closed = False

    def put(self, event: Event) -> None:
        with self._lock:
            if len(self._events) >= self._max:
                self._events.popleft()
                self.dropped += 1
            self._events.append(event)
        self._loop.call_soon_threadsafe(self._wake.set)

    def close(self) -> None:
        self.closed = True
        self._loop.call_soon_threadsafe(self._wake.set)

    async def next(self, timeout: float) -> list[Event] | None:
        """The events queued (waiting up to ``timeout`` seconds for one); None at timeout."""
        if not self._events and not self.closed:
            self._wake.clear()
            try:
                await asyncio.wait_for(self._wake.wait(), timeout)
            except TimeoutError:
                return None
        with self._lock:
            out = list(self._events)
            self._events.clear()
            dropped, self.dropped = self.dropped, 0
        if dropped:
            out.insert(0, Event(0, "lagged", {"dropped": dropped}))
        return out


class EventBus:
    """Fans events out to the subscriptions; safe to publish from any thread."""

    def __init__(self) -> None:
        self._ids = itertools.count(1)
        self._subscriptions: set[Subscription] = set()
        self._lock = threading.Lock()

    def publish(self, kind: str, data: Any) -> Event:
        with self._lock:
            event = Event(next(self._ids), kind, data)
            listeners = list(self._subscriptions)
        for subscription in listeners:
            subscription.put(event)
        return event

    def subscribe(self, loop: asyncio.AbstractEventLoop) -> Subscription:
        subscription = Subscription(loop)
        with self._lock:
            self._subscriptions.add(subscription)
        return subscription

    def unsubscribe(self, subscription: Subscription) -> None:
        with self._lock:
            self._subscriptions.discard(subscription)

    def close(self) -> None:
        """End every subscription (the service stops)."""
        with self._lock:
            listeners, self._subscriptions = list(self._subscriptions), set()
        for subscription in listeners:
            subscription.close()

    @property
    def listeners(self) -> int:
        return len(self._subscriptions)
