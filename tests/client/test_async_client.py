"""``gearvib.client.AsyncClient`` against a live ``gearvib serve``: the same calls awaited, a
coroutine progress callback, concurrent requests, typed errors and the timeout naming the job."""

import asyncio

import pytest
from fault_injection import slow_sweep
from support import Service, load_example

from gearvib.client import AsyncClient, InvalidInput, JobStatus, JobTimeout, NotFound
from gearvib.schemas.multiple_scales_analysis import MultipleScalesResult


async def follow_to_typed_result(url: str) -> tuple[list[JobStatus], MultipleScalesResult, dict]:
    seen: list[JobStatus] = []

    async def record(status: JobStatus) -> None:
        seen.append(status)

    async with AsyncClient(url) as client:
        job = await client.submit(slow_sweep(4, periods=300))
        await client.wait(job.id, timeout_s=120, callback=record)
        typed, raw = await asyncio.gather(
            client.result(job.id, MultipleScalesResult), client.result_json(job.id)
        )
    assert isinstance(typed, MultipleScalesResult)
    return seen, typed, raw


def test_async_follow_and_typed_result(service: Service) -> None:
    seen, typed, raw = asyncio.run(follow_to_typed_result(service.url))
    progress = [status.progress for status in seen]
    assert seen[-1].status == "succeeded" and progress[-1] == 1.0
    assert progress == sorted(progress) and any(0 < p < 1 for p in progress), progress
    assert typed.model_dump(mode="json") == raw


async def refusals(url: str) -> tuple[InvalidInput, NotFound, JobTimeout, str]:
    spec = load_example("geometry--table2.1-modified-helical")
    spec["design"]["pinion"]["teeth"] = 2
    async with AsyncClient(url) as client:
        with pytest.raises(InvalidInput) as invalid:
            await client.submit(spec)
        with pytest.raises(NotFound) as missing:
            await client.job_spec("no-such-job")
        job = await client.submit(slow_sweep(150))
        with pytest.raises(JobTimeout) as expired:
            await client.wait(job.id, timeout_s=0.3)
        assert (await client.cancel(job.id)).status == "cancelled"
    return invalid.value, missing.value, expired.value, job.id


def test_async_errors_carry_the_detail_and_the_job(service: Service) -> None:
    invalid, missing, expired, job_id = asyncio.run(refusals(service.url))
    assert invalid.detail[0]["loc"] == ["body", "design", "pinion", "teeth"]
    assert missing.status == 404 and missing.detail[0]["type"] == "not_found"
    assert expired.job_id == job_id and job_id in str(expired)
