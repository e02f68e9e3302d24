"""Changes that matter between a baseline review and a design review, check by check."""

from gearvib.schemas.review_analysis import CheckChange, CheckEntry, CompareSettings, Comparison

AMPLITUDE_CHECKS = ("transmission-error", "twist-moment", "dynamic-response")
"""Checks whose measured value is an amplitude: an increase is reported as such."""


def margin(entry: CheckEntry) -> float | None:
    """Distance of the measured value from the limit on the passing side, relative to the limit."""
    if entry.measured is None:
        return None
    distance = (
        entry.limit - entry.measured if entry.comparison == "<=" else entry.measured - entry.limit
    )
    return distance / abs(entry.limit) if entry.limit else distance


def _percent(before: float, after: float) -> float | None:
    return 100.0 * (after - before) / abs(before) if before else None


def _frequency_change(
    name: str, before: list[float], after: list[float], settings: CompareSettings
) -> CheckChange | None:
    shifts = [
        (_percent(b, a) or 0.0, i, b, a)
        for i, (b, a) in enumerate(zip(sorted(before), sorted(after)))
    ]
    large = [s for s in shifts if abs(s[0]) > settings.frequency_shift_percent]
    if not large:
        return None
    shift, index, b, a = max(large, key=lambda s: abs(s[0]))
    return CheckChange(
        check=name,
        kind="frequency-shift",
        regression=False,
        baseline=b,
        design=a,
        change_percent=shift,
        message=f"{len(large)} natural frequencies shifted by more than "
        f"{settings.frequency_shift_percent:g} %; the largest, number {index + 1}: {b:.1f} → "
        f"{a:.1f} Hz ({shift:+.1f} %)",
    )


def _entry_changes(
    before: CheckEntry, after: CheckEntry, settings: CompareSettings
) -> list[CheckChange]:
    name, unit = after.name, after.unit
    values = {"baseline": before.measured, "design": after.measured}
    change = None
    if before.measured is not None and after.measured is not None:
        change = _percent(before.measured, after.measured)
    changes = []
    if before.passed != after.passed:
        changes.append(
            CheckChange(
                check=name,
                kind="newly-failing" if before.passed else "newly-passing",
                regression=before.passed,
                change_percent=change,
                **values,
                message=f"{name} {'now fails' if before.passed else 'now passes'}: "
                f"{after.explanation}",
            )
        )
    old, new = margin(before), margin(after)
    if (
        old is not None
        and new is not None
        and old - new > settings.margin_loss_percent / 100
        and after.passed
    ):
        changes.append(
            CheckChange(
                check=name,
                kind="margin-lost",
                regression=True,
                change_percent=change,
                **values,
                message=f"{name}: margin to the limit {after.limit:g} {unit} down from "
                f"{100 * old:.1f} % to {100 * new:.1f} % of it",
            )
        )
    if (
        after.check in AMPLITUDE_CHECKS
        and change is not None
        and change > settings.increase_percent
    ):
        changes.append(
            CheckChange(
                check=name,
                kind="value-up",
                regression=True,
                change_percent=change,
                **values,
                message=f"{name}: {before.measured:.3g} → "
                f"{after.measured:.3g} {unit} ({change:+.1f} %)",
            )
        )
    shifted = _frequency_change(
        name, before.natural_frequencies_Hz, after.natural_frequencies_Hz, settings
    )
    return changes + ([shifted] if shifted else [])


def compare(
    baseline: list[CheckEntry], design: list[CheckEntry], settings: CompareSettings
) -> Comparison:
    """The changes from ``baseline`` to ``design`` (matched by check name) and the regressions."""
    earlier = {entry.name: entry for entry in baseline}
    changes: list[CheckChange] = []
    for entry in design:
        if entry.name in earlier:
            changes += _entry_changes(earlier[entry.name], entry, settings)
        else:
            changes.append(
                CheckChange(
                    check=entry.name,
                    kind="missing",
                    regression=False,
                    baseline=None,
                    design=entry.measured,
                    change_percent=None,
                    message=f"{entry.name}: the baseline has no check of this name",
                )
            )
    regressions = [c for c in changes if c.regression]
    return Comparison(changes=changes, regressions=regressions, regressed=bool(regressions))
