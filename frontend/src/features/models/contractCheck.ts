/**
 * Compile-time check that the shapes the views read (./types.ts, written from the review contract) are
 * what the server's OpenAPI document says (src/client/schema.d.ts, generated). A route whose answer drifts
 * from what the views expect fails ``npm run typecheck`` here. Nothing is exported for the app.
 */
import type { components } from "../../client/schema";
import type {
  AttachmentRead,
  CommentThread,
  DocumentRead,
  HistoryEvent,
  Inbox,
  RenderedDocument,
  TransitionRead,
  VersionDiff,
  VersionRead,
} from "./types";

type S = components["schemas"];
type Assignable<From, To> = [From] extends [To] ? true : false;
type Check<T extends true> = T;

export type ContractChecks = [
  Check<Assignable<S["ReviewThreadRead"][], CommentThread[]>>,
  Check<Assignable<S["DocumentRead"], DocumentRead>>,
  Check<Assignable<S["RenderedDocument"], RenderedDocument>>,
  Check<Assignable<S["AttachmentRead"], AttachmentRead>>,
  Check<Assignable<S["TransitionRead"], TransitionRead>>,
  Check<Assignable<S["HistoryEventRead"], HistoryEvent>>,
  Check<Assignable<S["InboxRead"], Inbox>>,
  Check<Assignable<S["VersionDiff"], VersionDiff>>,
  Check<Assignable<S["VersionRead"], VersionRead>>,
];
