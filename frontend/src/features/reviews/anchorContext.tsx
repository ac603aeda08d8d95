/**
 * The anchor a new comment will have, shared by the version page's two tabs: a click on a figure point
 * (model tab) or on a section's "Comment" button (review tab) sets it and brings the new-comment form
 * into view; a chip's click leads to its target (:func:`anchorTarget`): the figure at that frequency, or
 * the section.
 */
import { createContext, useContext, useMemo, useState, type ReactNode } from "react";
import { navigate, routePath, withQuery } from "../../router";
import type { VersionIds } from "../models/api";
import type { Anchor } from "../models/types";
import { anchorTarget, targetQuery } from "./anchors";

export interface AnchorPicker {
  /** may the caller comment now (a review participant, the review still open) */
  enabled: boolean;
  pending: Anchor | null;
  /** set the new comment's anchor and open the review tab at the form */
  pick: (anchor: Anchor) => void;
  clear: () => void;
  /** follow a chip to its figure or section */
  follow: (anchor: Anchor | null) => void;
}

const NOOP: AnchorPicker = { enabled: false, pending: null, pick: () => {}, clear: () => {}, follow: () => {} };
const Ctx = createContext<AnchorPicker>(NOOP);

export function useAnchorPicker(): AnchorPicker {
  return useContext(Ctx);
}

/** Scroll to an element once it exists (the tab may still be rendering). */
export function scrollWhenThere(selector: string, tries = 40): void {
  const el = document.querySelector<HTMLElement>(selector);
  if (el) {
    el.scrollIntoView?.({ block: "start", behavior: "smooth" });
    el.classList.add("anchor-highlight");
    window.setTimeout(() => el.classList.remove("anchor-highlight"), 2000);
    return;
  }
  if (tries > 0) window.setTimeout(() => scrollWhenThere(selector, tries - 1), 100);
}

export function AnchorPickerProvider({ ids, enabled, children }: { ids: VersionIds; enabled: boolean; children: ReactNode }) {
  const [pending, setPending] = useState<Anchor | null>(null);
  const value = useMemo<AnchorPicker>(() => {
    const reviewPath = routePath({ name: "versionReview", projectId: ids.project_id, modelId: ids.model_id, versionId: ids.version_id });
    const modelPath = routePath({ name: "modelVersion", projectId: ids.project_id, modelId: ids.model_id, versionId: ids.version_id });
    return {
      enabled,
      pending,
      pick: (anchor) => {
        setPending(anchor);
        navigate(reviewPath);
        scrollWhenThere("[data-testid='new-comment']");
      },
      clear: () => setPending(null),
      follow: (anchor) => {
        const target = anchorTarget(anchor);
        if (!target) return;
        if (target.tab === "review") {
          navigate(reviewPath);
          scrollWhenThere(`#section-${target.section}`);
        } else {
          navigate(withQuery(modelPath, targetQuery(target)));
          scrollWhenThere("[data-anchor-target='true']");
        }
      },
    };
  }, [ids.project_id, ids.model_id, ids.version_id, enabled, pending]);
  return <Ctx.Provider value={value}>{children}</Ctx.Provider>;
}
