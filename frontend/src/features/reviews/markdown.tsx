/**
 * A small Markdown renderer for the document editor's live preview, producing React elements (never
 * HTML strings: nothing typed can inject markup or script). It covers what the description document
 * uses — headings (#…######), paragraphs, bullet and numbered lists, block quotes, fenced code, `code`,
 * **bold**, *italic*, [links](https://…) (http, https and mailto only) — and shows guidance comments
 * ``<!-- … -->`` not at all and directives ``{{parameters}}`` as a placeholder chip (the server inserts the
 * tables and figures when it renders the document). The server's rendering (the Review tab, HTML, PDF)
 * remains the reference; this is a preview while typing.
 */
import type { ReactNode } from "react";

type Block =
  | { t: "h"; level: number; text: string }
  | { t: "p"; text: string }
  | { t: "ul" | "ol"; items: string[] }
  | { t: "quote"; text: string }
  | { t: "code"; text: string }
  | { t: "directive"; name: string };

const DIRECTIVE_LINE = /^\{\{\s*([a-z]+(?::[a-z_]+)?)\s*\}\}$/;

/** The blocks of a Markdown text (guidance comments removed first). */
export function blocks(markdown: string): Block[] {
  const lines = (markdown ?? "").replace(/<!--[\s\S]*?(?:-->|$)/g, "").split(/\r?\n/);
  const out: Block[] = [];
  let para: string[] = [];
  const flush = () => {
    if (para.length) out.push({ t: "p", text: para.join(" ") });
    para = [];
  };
  for (let i = 0; i < lines.length; i++) {
    const line = lines[i];
    const trimmed = line.trim();
    if (trimmed.startsWith("```")) {
      flush();
      const code: string[] = [];
      for (i++; i < lines.length && !lines[i].trim().startsWith("```"); i++) code.push(lines[i]);
      out.push({ t: "code", text: code.join("\n") });
      continue;
    }
    if (trimmed === "") {
      flush();
      continue;
    }
    const h = /^(#{1,6})\s+(.*)$/.exec(trimmed);
    const d = DIRECTIVE_LINE.exec(trimmed);
    const ul = /^[-*+]\s+(.*)$/.exec(trimmed);
    const ol = /^\d+[.)]\s+(.*)$/.exec(trimmed);
    const q = /^>\s?(.*)$/.exec(trimmed);
    if (h) {
      flush();
      out.push({ t: "h", level: h[1].length, text: h[2] });
    } else if (d) {
      flush();
      out.push({ t: "directive", name: d[1] });
    } else if (ul || ol) {
      flush();
      const kind = ul ? "ul" : "ol";
      const last = out[out.length - 1];
      const item = (ul ?? ol)![1];
      if (last && last.t === kind) last.items.push(item);
      else out.push({ t: kind, items: [item] });
    } else if (q) {
      flush();
      const last = out[out.length - 1];
      if (last && last.t === "quote") last.text += ` ${q[1]}`;
      else out.push({ t: "quote", text: q[1] });
    } else {
      const last = out[out.length - 1];
      if (para.length === 0 && last && (last.t === "ul" || last.t === "ol") && /^\s+/.test(line)) last.items[last.items.length - 1] += ` ${trimmed}`;
      else para.push(trimmed);
    }
  }
  flush();
  return out;
}

const INLINE = /(`[^`]+`)|(\*\*[^*]+\*\*|__[^_]+__)|(\*[^*\s][^*]*\*|_[^_\s][^_]*_)|(\[[^\]]+\]\([^)\s]+\))|(\{\{\s*[a-z]+(?::[a-z_]+)?\s*\}\})/g;

function safeHref(href: string): string | null {
  return /^(https?:|mailto:)/i.test(href) ? href : null;
}

/** Inline Markdown → React nodes. */
export function inline(text: string, key = "i"): ReactNode[] {
  const out: ReactNode[] = [];
  let last = 0;
  let n = 0;
  for (const m of text.matchAll(INLINE)) {
    const at = m.index ?? 0;
    if (at > last) out.push(text.slice(last, at));
    const k = `${key}-${n++}`;
    const s = m[0];
    if (m[1]) out.push(<code key={k}>{s.slice(1, -1)}</code>);
    else if (m[2]) out.push(<strong key={k}>{inline(s.slice(2, -2), k)}</strong>);
    else if (m[3]) out.push(<em key={k}>{inline(s.slice(1, -1), k)}</em>);
    else if (m[4]) {
      const link = /^\[([^\]]+)\]\(([^)\s]+)\)$/.exec(s)!;
      const href = safeHref(link[2]);
      out.push(
        href ? (
          <a key={k} href={href} target="_blank" rel="noopener noreferrer">
            {inline(link[1], k)}
          </a>
        ) : (
          <span key={k}>{inline(link[1], k)}</span>
        ),
      );
    } else if (m[5]) out.push(<span key={k} className="chip directive">{s}</span>);
    last = at + s.length;
  }
  if (last < text.length) out.push(text.slice(last));
  return out;
}

export function MarkdownPreview({ text, directiveLabel, testId }: { text: string; directiveLabel: (name: string) => string; testId?: string }) {
  const bs = blocks(text);
  return (
    <div className="markdown-preview" data-testid={testId}>
      {bs.map((b, i) => {
        const k = `b${i}`;
        switch (b.t) {
          case "h": {
            const H = `h${Math.min(6, b.level + 2)}` as "h3";
            return <H key={k}>{inline(b.text, k)}</H>;
          }
          case "p":
            return <p key={k}>{inline(b.text, k)}</p>;
          case "ul":
            return <ul key={k}>{b.items.map((it, j) => <li key={j}>{inline(it, `${k}-${j}`)}</li>)}</ul>;
          case "ol":
            return <ol key={k}>{b.items.map((it, j) => <li key={j}>{inline(it, `${k}-${j}`)}</li>)}</ol>;
          case "quote":
            return <blockquote key={k}>{inline(b.text, k)}</blockquote>;
          case "code":
            return (
              <pre key={k}>
                <code>{b.text}</code>
              </pre>
            );
          case "directive":
            return (
              <p key={k} className="directive-placeholder">
                <span className="chip directive">{directiveLabel(b.name)}</span>
              </p>
            );
        }
      })}
    </div>
  );
}
