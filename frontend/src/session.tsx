/** The signed-in user, shared by the views. */
import { createContext, useContext } from "react";
import type { MeRead, SessionRead } from "./api/types";

export interface SessionState {
  session: SessionRead;
  me: MeRead;
  signOut: () => Promise<void>;
}

export const SessionContext = createContext<SessionState | null>(null);

export function useSession(): SessionState {
  const s = useContext(SessionContext);
  if (!s) throw new Error("useSession outside a signed-in view");
  return s;
}
