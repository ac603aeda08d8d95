/**
 * The comment thread of a version: threads with their replies, each anchor shown as a chip ("Mx",
 * "100–200 Hz", "line 42.5 Hz", "section ③", "Fx · 20 Hz · line plot") that leads to its figure or section
 * (the filter chips above the list filter it), resolve / reopen on a thread, reply (the version's supplier
 * and the reviewers), edit one's own comment, and a new comment anchored by clicking — a figure point on
 * the Model tab, a section's "Comment" button in the document — or to an axis picked from a list; nothing
 * is typed. A version whose review is over takes no more comments (the server says 409).
 */
import { maxLengthOf } from "../../api/limits";
import { useId, useMemo, useState } from "react";
import { useDraft } from "../../ui/draft";
import { formatDateTime } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { anchorChip, anchorKey, anchorTarget, apiAnchor } from "./anchors";
import { useAnchorPicker } from "./anchorContext";
import { addComment, comments as fetchComments, editComment, setResolved, type VersionIds } from "../models/api";
import { canComment } from "../models/permissions";
import { buildThreads, isResolved, threadAnchors, threadCounts, visibleThreads, type ThreadFilter } from "./threads";
import { FIGURE_NAMES, type Anchor, type CommentBase, type CommentThread, type VersionRead } from "../models/types";
import { useSession } from "../../session";
import { Loading, ProblemMessage, SelectField, useLoad } from "../../ui/common";
import { Card } from "../models/parts";

const CLOSED = new Set(["approved", "changes_requested", "withdrawn", "superseded"]);

export function useChipWords() {
  const { t } = useI18n();
  return useMemo(
    () => ({ line: t("anchor.line"), section: t("anchor.section"), figures: Object.fromEntries(FIGURE_NAMES.map((f) => [f, t(`anchor.figure.${f}` as MessageKey)])) }),
    [t],
  );
}

export function AnchorChip({ anchor, onClick, pressed }: { anchor: Anchor | null; onClick?: () => void; pressed?: boolean }) {
  const words = useChipWords();
  const text = anchorChip(anchor, words);
  if (!text) return null;
  if (onClick)
    return (
      <button type="button" className="chip" aria-pressed={pressed} onClick={onClick} data-anchor={anchorKey(anchor)}>
        {text}
      </button>
    );
  return (
    <span className="chip" data-anchor={anchorKey(anchor)}>
      {text}
    </span>
  );
}

/** A thread's chip: a link to what it points at — the figure at that frequency, or the section. */
export function FollowChip({ anchor }: { anchor: Anchor | null }) {
  const { t } = useI18n();
  const words = useChipWords();
  const picker = useAnchorPicker();
  const text = anchorChip(anchor, words);
  const target = anchorTarget(anchor);
  if (!text) return null;
  if (target)
    return (
      <button
        type="button"
        className="chip chip-link"
        onClick={() => picker.follow(anchor)}
        data-anchor={anchorKey(anchor)}
        data-testid="follow-chip"
        title={target.tab === "review" ? t("anchor.goSection") : t("anchor.goFigure")}
      >
        {text}
      </button>
    );
  return (
    <span className="chip" data-anchor={anchorKey(anchor)}>
      {text}
    </span>
  );
}

export function CommentsCard({ ids, version, refresh = 0 }: { ids: VersionIds; version: VersionRead; refresh?: number }) {
  const { t } = useI18n();
  const { me } = useSession();
  const list = useLoad((signal) => fetchComments(ids, signal), [ids.version_id, refresh]);
  const [filter, setFilter] = useState<ThreadFilter>("all");
  const [anchor, setAnchor] = useState("");
  const threads = useMemo(() => buildThreads(list.data ?? []), [list.data]);
  const counts = threadCounts(threads);
  const shown = visibleThreads(threads, filter, anchor);
  const anchors = threadAnchors(threads);
  const closed = CLOSED.has(version.state);
  const mayWrite = canComment(me, ids.project_id) && !closed;
  return (
    <Card
      id="comments-title"
      title={t("comments.title")}
      testId="comments"
      actions={<span className="muted">{t("comments.counts", { open: counts.open, resolved: counts.resolved })}</span>}
    >
      {threads.length > 0 && (
        <div className="plot-controls comment-filters">
          <SelectField
            label={t("comments.show")}
            value={filter}
            onChange={(v) => setFilter(v as ThreadFilter)}
            options={(["all", "open", "resolved"] as ThreadFilter[]).map((f) => ({ value: f, label: t(`comments.filter.${f}` as MessageKey) }))}
          />
          {anchors.length > 0 && (
            <div role="group" aria-label={t("comments.byAnchor")} className="chips">
              {anchors.map((a) => (
                <AnchorChip key={a.key} anchor={a.thread.anchor} pressed={anchor === a.key} onClick={() => setAnchor(anchor === a.key ? "" : a.key)} />
              ))}
            </div>
          )}
        </div>
      )}
      <ProblemMessage error={list.error} compact />
      {list.loading && !list.data && <Loading />}
      {list.data && threads.length === 0 && <p className="muted">{t("comments.none")}</p>}
      <ol className="threads" data-testid="threads">
        {shown.map((th) => (
          <ThreadView key={th.id} ids={ids} thread={th} mayWrite={mayWrite} onChanged={list.reload} />
        ))}
      </ol>
      {closed && <p className="muted">{t("comments.closed")}</p>}
      {mayWrite && <NewComment ids={ids} axes={version.axes} onPosted={list.reload} />}
    </Card>
  );
}

function Comment({ projectId, comment, mayEdit, onChanged }: { projectId: string; comment: CommentBase; mayEdit: boolean; onChanged: () => void }) {
  const { t, locale } = useI18n();
  const [editing, setEditing] = useState(false);
  const [body, setBody] = useState(comment.body);
  const [error, setError] = useState<unknown>(null);
  const id = useId();
  return (
    <div className="comment" data-comment={comment.id}>
      <p className="comment-meta">
        <strong>{comment.author?.display_name ?? t("comments.someone")}</strong> <time dateTime={comment.created_at}>{formatDateTime(comment.created_at, locale)}</time>
        {comment.updated_at && comment.updated_at !== comment.created_at && <span className="muted"> · {t("comments.edited")}</span>}
        {mayEdit && !editing && (
          <>
            {" · "}
            <button type="button" className="button-link" onClick={() => setEditing(true)} aria-label={t("comments.editOne", { who: comment.author?.display_name ?? "" })}>
              {t("comments.edit")}
            </button>
          </>
        )}
      </p>
      {editing ? (
        <form
          onSubmit={(e) => {
            e.preventDefault();
            editComment(projectId, comment.id, body)
              .then(() => {
                setEditing(false);
                onChanged();
              })
              .catch(setError);
          }}
        >
          <label htmlFor={`${id}-edit`} className="sr-only">
            {t("comments.editLabel")}
          </label>
          <textarea id={`${id}-edit`} rows={3} value={body} onChange={(e) => setBody(e.target.value)} />
          <ProblemMessage error={error} compact />
          <div className="actions">
            <button type="submit" disabled={!body.trim()}>
              {t("comments.saveEdit")}
            </button>
            <button type="button" onClick={() => setEditing(false)}>
              {t("common.cancel")}
            </button>
          </div>
        </form>
      ) : (
        <p className="comment-body">{comment.body}</p>
      )}
    </div>
  );
}

function ThreadView({ ids, thread, mayWrite, onChanged }: { ids: VersionIds; thread: CommentThread; mayWrite: boolean; onChanged: () => void }) {
  const { t, locale } = useI18n();
  const { me } = useSession();
  const [reply, setReply, clearReply] = useDraft(`reply.${thread.id}`);
  const [replying, setReplying] = useState(() => reply !== "");
  const [error, setError] = useState<unknown>(null);
  const resolved = isResolved(thread);
  const id = useId();
  const resolvedBy = typeof thread.resolved_by === "object" && thread.resolved_by ? thread.resolved_by.display_name : null;
  return (
    <li className={`thread ${resolved ? "thread-resolved" : ""}`} data-testid="thread" data-resolved={resolved ? "true" : "false"} data-anchor={anchorKey(thread.anchor)}>
      <div className="thread-head">
        <FollowChip anchor={thread.anchor} />
        {resolved && (
          <span className="badge">
            {t("comments.resolved")}
            {thread.resolved_at ? ` ${formatDateTime(thread.resolved_at, locale)}` : ""}
            {resolvedBy ? ` · ${resolvedBy}` : ""}
          </span>
        )}
      </div>
      <Comment projectId={ids.project_id} comment={thread} mayEdit={mayWrite && thread.author?.id === me.id} onChanged={onChanged} />
      {thread.replies.length > 0 && (
        <ol className="replies">
          {thread.replies.map((r) => (
            <li key={r.id}>
              <Comment projectId={ids.project_id} comment={r} mayEdit={mayWrite && r.author?.id === me.id} onChanged={onChanged} />
            </li>
          ))}
        </ol>
      )}
      <ProblemMessage error={error} compact />
      {mayWrite && (
        <div className="thread-actions">
          {!replying && (
            <button type="button" onClick={() => setReplying(true)}>
              {t("comments.reply")}
            </button>
          )}
          <button
            type="button"
            onClick={() =>
              void setResolved(ids.project_id, thread.id, !resolved)
                .then(onChanged)
                .catch(setError)
            }
            data-testid={resolved ? "reopen" : "resolve"}
          >
            {resolved ? t("comments.reopen") : t("comments.resolve")}
          </button>
        </div>
      )}
      {replying && (
        <form
          className="reply-form"
          onSubmit={(e) => {
            e.preventDefault();
            addComment(ids, { body: reply, parent_id: thread.id })
              .then(() => {
                clearReply();
                setReplying(false);
                onChanged();
              })
              .catch(setError);
          }}
        >
          <label htmlFor={`${id}-reply`}>{t("comments.replyLabel")}</label>
          <textarea id={`${id}-reply`} rows={3} maxLength={maxLengthOf("CommentCreate", "body")} value={reply} onChange={(e) => setReply(e.target.value)} autoFocus />
          <div className="actions">
            <button type="submit" className="button-primary" disabled={!reply.trim()}>
              {t("comments.postReply")}
            </button>
            <button type="button" onClick={() => setReplying(false)}>
              {t("common.cancel")}
            </button>
          </div>
        </form>
      )}
    </li>
  );
}

function NewComment({ ids, axes, onPosted }: { ids: VersionIds; axes: string[]; onPosted: () => void }) {
  const { t } = useI18n();
  const id = useId();
  const picker = useAnchorPicker();
  // kept across a re-sign-in (the session may end while a reviewer types)
  const [body, setBody, clearBody] = useDraft(`comment.${ids.version_id}`);
  const [axis, setAxis] = useState("");
  const [touched, setTouched] = useState(false);
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<unknown>(null);
  const anchor: Anchor | null = picker.pending ?? (axis ? { kind: "axis", axis } : null);
  const bodyProblem = touched && !body.trim() ? t("comments.bodyRequired") : null;
  return (
    <form
      className="new-comment"
      aria-labelledby={`${id}-title`}
      data-testid="new-comment"
      onSubmit={(e) => void (async () => {
        e.preventDefault();
        setTouched(true);
        if (!body.trim()) return;
        setBusy(true);
        setError(null);
        try {
          await addComment(ids, { body, anchor: apiAnchor(anchor) });
          clearBody();
          setAxis("");
          picker.clear();
          setTouched(false);
          onPosted();
        } catch (err) {
          setError(err);
        } finally {
          setBusy(false);
        }
      })()}
    >
      <h3 id={`${id}-title`}>{t("comments.new")}</h3>
      <div className="field anchor-field" data-testid="anchor-preview">
        {picker.pending ? (
          <p>
            {t("comments.about")} <AnchorChip anchor={picker.pending} />{" "}
            <button type="button" className="button-link" onClick={picker.clear} data-testid="clear-anchor">
              {t("comments.clearAnchor")}
            </button>
          </p>
        ) : (
          <SelectField
            label={t("comments.about")}
            value={axis}
            onChange={setAxis}
            options={[{ value: "", label: t("comments.wholeVersion") }, ...axes.map((a) => ({ value: a, label: t("comments.axisOption", { axis: a }) }))]}
          />
        )}
        <p className="hint">{t("comments.anchorByClick")}</p>
      </div>
      <div className={`field ${bodyProblem ? "field-invalid" : ""}`}>
        <label htmlFor={`${id}-body`}>{t("comments.body")}</label>
        <textarea id={`${id}-body`} rows={4} maxLength={maxLengthOf("CommentCreate", "body")} value={body} onChange={(e) => setBody(e.target.value)} aria-invalid={bodyProblem ? true : undefined} />
        {bodyProblem && (
          <p className="field-error" role="alert">
            {bodyProblem}
          </p>
        )}
      </div>
      <ProblemMessage error={error} compact />
      <div className="actions">
        <button type="submit" className="button-primary" disabled={busy} data-testid="post-comment">
          {t("comments.post")}
        </button>
      </div>
    </form>
  );
}
