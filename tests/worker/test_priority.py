"""A real Celery node's pool processes compute ``GEARVIB_WORKER_NICE`` (here 5) niceness levels
below the node, whose main process (the lease heartbeat) keeps its niceness."""

import os
from pathlib import Path

from fault_injection import Cluster, niceness
from support import wait_for

NICE = 5


def test_celery_pool_processes_run_below_the_node(tmp_path: Path, postgres_url: str) -> None:
    base = os.getpriority(os.PRIO_PROCESS, 0)
    with Cluster(tmp_path, postgres_url, {}) as cluster:
        node = cluster.worker("nice", concurrency=2, GEARVIB_WORKER_NICE=str(NICE))
        node_pid = node.node_pid()
        assert node_pid is not None and niceness(node_pid) == base
        pool = node.pool()
        assert len(pool) == 2
        expected = min(base + NICE, 19)
        wait_for(lambda: [niceness(pid) for pid in pool] == [expected] * 2, 30, cluster.log)
