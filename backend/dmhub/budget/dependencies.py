"""Budget permissions and the visibility of its path parameters.

A budget combines the models of every organisation's sources, so it is read with ``budget:read`` (every
role but supplier) and written with ``budget:write`` (system engineers: reviewers). Every object of the
budget is visible to the members of its project (a supplier then meets the 403 of its role)."""

from __future__ import annotations

import uuid
from typing import Annotated, Any

from fastapi import Depends
from sqlalchemy.orm import Session

from dmhub.auth.roles import Permission
from dmhub.budget.models import (
    BudgetEvaluationPoint,
    BudgetInstallation,
    BudgetResult,
    BudgetScenario,
    BudgetTransferFunction,
)
from dmhub.core.deps import SessionDep
from dmhub.projects.access import ProjectAccess, found_or_404, require, visible_path_object

BudgetReader = Annotated[ProjectAccess, Depends(require(Permission.BUDGET_READ))]
BudgetWriter = Annotated[ProjectAccess, Depends(require(Permission.BUDGET_WRITE))]


def _in_project(session: Session, row_type: Any, object_id: uuid.UUID, access: ProjectAccess | None) -> Any:
    if access is None:
        return None
    found = session.get(row_type, object_id)
    if found is None or found.project_id != access.project.id:
        return None
    return found


@visible_path_object("installation_id")
def visible_installation(
    session: Session, installation_id: uuid.UUID, access: ProjectAccess | None
) -> BudgetInstallation | None:
    return _in_project(session, BudgetInstallation, installation_id, access)  # type: ignore[no-any-return]


@visible_path_object("scenario_id")
def visible_scenario(
    session: Session, scenario_id: uuid.UUID, access: ProjectAccess | None
) -> BudgetScenario | None:
    return _in_project(session, BudgetScenario, scenario_id, access)  # type: ignore[no-any-return]


@visible_path_object("point_id")
def visible_point(
    session: Session, point_id: uuid.UUID, access: ProjectAccess | None
) -> BudgetEvaluationPoint | None:
    return _in_project(session, BudgetEvaluationPoint, point_id, access)  # type: ignore[no-any-return]


@visible_path_object("transfer_function_id")
def visible_transfer_function(
    session: Session, transfer_function_id: uuid.UUID, access: ProjectAccess | None
) -> BudgetTransferFunction | None:
    return _in_project(session, BudgetTransferFunction, transfer_function_id, access)  # type: ignore[no-any-return]


@visible_path_object("budget_result_id")
def visible_result(
    session: Session, budget_result_id: uuid.UUID, access: ProjectAccess | None
) -> BudgetResult | None:
    return _in_project(session, BudgetResult, budget_result_id, access)  # type: ignore[no-any-return]


def readable_installation(
    installation_id: uuid.UUID, access: BudgetReader, session: SessionDep
) -> BudgetInstallation:
    return found_or_404(visible_installation(session, installation_id, access), "installation")


def editable_installation(
    installation_id: uuid.UUID, access: BudgetWriter, session: SessionDep
) -> BudgetInstallation:
    return found_or_404(visible_installation(session, installation_id, access), "installation")


def readable_scenario(scenario_id: uuid.UUID, access: BudgetReader, session: SessionDep) -> BudgetScenario:
    return found_or_404(visible_scenario(session, scenario_id, access), "scenario")


def editable_scenario(scenario_id: uuid.UUID, access: BudgetWriter, session: SessionDep) -> BudgetScenario:
    return found_or_404(visible_scenario(session, scenario_id, access), "scenario")


def readable_point(point_id: uuid.UUID, access: BudgetReader, session: SessionDep) -> BudgetEvaluationPoint:
    return found_or_404(visible_point(session, point_id, access), "evaluation point")


def editable_point(point_id: uuid.UUID, access: BudgetWriter, session: SessionDep) -> BudgetEvaluationPoint:
    return found_or_404(visible_point(session, point_id, access), "evaluation point")


def readable_transfer_function(
    transfer_function_id: uuid.UUID, access: BudgetReader, session: SessionDep
) -> BudgetTransferFunction:
    return found_or_404(visible_transfer_function(session, transfer_function_id, access), "transfer function")


def editable_transfer_function(
    transfer_function_id: uuid.UUID, access: BudgetWriter, session: SessionDep
) -> BudgetTransferFunction:
    return found_or_404(visible_transfer_function(session, transfer_function_id, access), "transfer function")


def readable_result(budget_result_id: uuid.UUID, access: BudgetReader, session: SessionDep) -> BudgetResult:
    return found_or_404(visible_result(session, budget_result_id, access), "budget result")


ReadableInstallation = Annotated[BudgetInstallation, Depends(readable_installation)]
EditableInstallation = Annotated[BudgetInstallation, Depends(editable_installation)]
ReadableScenario = Annotated[BudgetScenario, Depends(readable_scenario)]
EditableScenario = Annotated[BudgetScenario, Depends(editable_scenario)]
ReadablePoint = Annotated[BudgetEvaluationPoint, Depends(readable_point)]
EditablePoint = Annotated[BudgetEvaluationPoint, Depends(editable_point)]
ReadableTransferFunction = Annotated[BudgetTransferFunction, Depends(readable_transfer_function)]
EditableTransferFunction = Annotated[BudgetTransferFunction, Depends(editable_transfer_function)]
ReadableResult = Annotated[BudgetResult, Depends(readable_result)]
