"""``dmhub demo``: load the demo data (idempotent) and print the demo logins."""

from __future__ import annotations

import argparse
import sys

from dmhub.core.commands import extension


def cmd_demo(args: argparse.Namespace) -> int:
    from dmhub.core.config import get_settings
    from dmhub.core.db import Database
    from dmhub.demo.budget import load_demo_budget
    from dmhub.demo.models import DEMO_MODEL_NAME, load_demo_models
    from dmhub.demo.requirements import load_demo_requirements
    from dmhub.demo.service import DEMO_PROJECT, load_demo, logins_table
    from dmhub.demo.wheel_campaign import load_demo_campaign

    settings = get_settings()
    if settings.environment == "production" and not args.force:
        print(
            "refusing to create demo accounts with published passwords in production "
            "(use --force if you mean it)",
            file=sys.stderr,
        )
        return 2
    db = Database(settings.database_url)
    try:
        with db.session() as session:
            data = load_demo(session, settings=settings)
            campaign = load_demo_campaign(
                session,
                settings=settings,
                project_id=data.project_id,
                organisation_id=data.organisation_ids["supplier_a"],
                actor_id=data.user_ids["supplier_a"],
            )
            requirement = load_demo_requirements(
                session, project_id=data.project_id, actor_id=data.user_ids["reviewer"]
            )
            models = load_demo_models(
                session,
                settings=settings,
                project_id=data.project_id,
                campaign=campaign,
                supplier_id=data.user_ids["supplier_a"],
                reviewer_id=data.user_ids["reviewer"],
                requirement_set_id=requirement.requirement_set_id,
            )
            budget = load_demo_budget(session, settings=settings, demo=data)
    finally:
        db.dispose()
    state = f"{data.changes} change(s)" if data.changes else "already complete"
    wheel = "loaded" if campaign.created else "already there"
    print(
        f"Demo project {DEMO_PROJECT!r} ({state}); demo wheel campaign {wheel} ({len(campaign.run_ids)} runs)."
    )
    print(f"TYPE-M requirement set {'loaded' if requirement.created else 'already there'}.")
    states = ", ".join(f"v{n} {s.replace('_', ' ')}" for n, s in sorted(models.states.items()))
    print(f"Demo model {DEMO_MODEL_NAME!r}: {states} ({models.changes} change(s)).")
    for note in models.notes:
        print(f"  note: {note}")
    print(
        f"Demo system budget: {len(budget.installation_ids)} installations, {len(budget.scenario_ids)} "
        f"scenarios ({budget.changes} change(s)); run it with a budget.analyse job."
    )
    print("Demo logins:")
    print(logins_table(data))
    return 0


@extension
def add_demo_command(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser(
        "demo", help="load the demo project, accounts and wheel campaign (idempotent) and print the logins"
    )
    p.add_argument("--force", action="store_true", help="also in production (demo passwords are public!)")
    p.set_defaults(handler=cmd_demo)
