"""OctoTrav: a client of the octotrav-server traversability map over DDS.

>>> import octotrav
>>> c = octotrav.Client(domain=0, timeout=5.0)
>>> v = c.query_points([[0.0, 0.0, 0.0]])
>>> v["state"][0] == octotrav.TRAVERSABLE

Answers are numpy structured arrays with the fields of :data:`VOXEL_DTYPE`; errors from the
server raise :class:`Error` with the server's message, no answer in time raises
:class:`Timeout`.
"""

from octotrav._core import Error, Timeout
from octotrav.client import (
    NON_TRAVERSABLE,
    TOUCHED,
    TRAVERSABLE,
    UNKNOWN,
    VOXEL_DTYPE,
    Client,
)

__all__ = [
    "Client",
    "Error",
    "Timeout",
    "TRAVERSABLE",
    "NON_TRAVERSABLE",
    "UNKNOWN",
    "TOUCHED",
    "VOXEL_DTYPE",
]
