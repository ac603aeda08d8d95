import type { EquipmentRead } from "../../api/types";
import { formatDateTime, formatNumber, formatQuantity, formatRange, formatVector, prettyUnit } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { Placeholder, Properties } from "../../ui/common";

/** Everything known about a device, each number with its unit. */
export function EquipmentProperties({ equipment: e }: { equipment: EquipmentRead }) {
  const { t, label, locale } = useI18n();
  const q = (v: number | null | undefined, unit: string) => formatQuantity(v, unit, locale);
  const mp = e.mass_properties;
  const props = e.properties;
  return (
    <div className="grid grid-2 equipment-properties">
      <section className="card" aria-labelledby="eq-identity">
        <h2 id="eq-identity">{t("equipment.identity")}</h2>
        <Properties
          testId="equipment-identity"
          items={[
            [t("equipment.kind"), label("kind", e.kind)],
            [t("equipment.type"), e.type_designation || "—"],
            [t("equipment.serial"), e.serial || "—"],
            [t("equipment.build"), e.build ? label("build", e.build) : "—"],
            [t("equipment.referencePoint"), e.interface?.reference_point ?? "—"],
            [t("equipment.axes"), e.interface?.axes ?? "—"],
            [t("common.created"), formatDateTime(e.created_at, locale)],
          ]}
        />
      </section>
      <section className="card" aria-labelledby="eq-mass">
        <h2 id="eq-mass">{t("equipment.massProperties")}</h2>
        {mp ? (
          <>
            <Properties
              testId="mass-properties"
              items={[
                [t("equipment.mass"), q(mp.mass_kg, "kg")],
                [t("equipment.cg"), formatVector(mp.cg_m, "m", locale)],
                [t("equipment.inertiaAbout"), mp.inertia_about === "reference_point" ? t("equipment.aboutRef") : t("equipment.aboutCg")],
              ]}
            />
            <table className="matrix" aria-label={`${t("equipment.inertia")} [${prettyUnit("kg m^2")}]`}>
              <caption>
                {t("equipment.inertia")} [{prettyUnit("kg m^2")}]
              </caption>
              <thead>
                <tr>
                  <td />
                  {["X", "Y", "Z"].map((a) => (
                    <th scope="col" key={a}>
                      {a}
                    </th>
                  ))}
                </tr>
              </thead>
              <tbody>
                {mp.inertia_kgm2.map((row, i) => (
                  <tr key={i}>
                    <th scope="row">{["X", "Y", "Z"][i]}</th>
                    {row.map((v, j) => (
                      <td key={j}>{formatNumber(v, locale)}</td>
                    ))}
                  </tr>
                ))}
              </tbody>
            </table>
          </>
        ) : (
          <Placeholder>{t("equipment.noMass")}</Placeholder>
        )}
      </section>
      {props && (
        <section className="card" aria-labelledby="eq-kind">
          <h2 id="eq-kind">{t(`equipment.props.${props.kind}`)}</h2>
          {props.kind === "wheel" && (
            <>
              <Properties
                testId="wheel-properties"
                items={[
                  [t("wheel.speedRange"), formatRange(props.speed_min_rpm, props.speed_max_rpm, "rpm", locale)],
                  [t("wheel.rotorIzz"), q(props.rotor_izz_kgm2, "kg m^2")],
                  [t("wheel.rotorIrr"), q(props.rotor_irr_kgm2, "kg m^2")],
                  [t("wheel.momentum"), q(props.angular_momentum_nms, "N m s")],
                ]}
              />
              <h3 className="subhead">{t("wheel.bearing")}</h3>
              {props.bearing ? (
                <Properties
                  testId="bearing"
                  items={[
                    [t("bearing.ballDiameter"), `${q(props.bearing.ball_diameter_m, "m")} (${q(props.bearing.ball_diameter_m * 1000, "mm")})`],
                    [t("bearing.pitchDiameter"), `${q(props.bearing.pitch_diameter_m, "m")} (${q(props.bearing.pitch_diameter_m * 1000, "mm")})`],
                    [t("bearing.contactAngle"), q(props.bearing.contact_angle_deg, "deg")],
                    [t("bearing.ballCount"), formatNumber(props.bearing.ball_count, locale)],
                    [t("bearing.rotatingRing"), props.bearing.rotating_ring === "outer" ? t("bearing.outer") : t("bearing.inner")],
                  ]}
                />
              ) : (
                <Placeholder>{t("wheel.noBearing")}</Placeholder>
              )}
            </>
          )}
          {props.kind === "gyro" && (
            <Properties
              items={[
                [t("gyro.count"), formatNumber(props.gyro_count, locale)],
                [t("gyro.spinRate"), q(props.spin_rate_hz, "Hz")],
                [t("gyro.isolatorFrequency"), q(props.isolator?.natural_frequency_hz, "Hz")],
                [t("gyro.isolatorDamping"), formatNumber(props.isolator?.damping_ratio, locale)],
              ]}
            />
          )}
          {props.kind === "cryocooler" && (
            <Properties
              items={[
                [t("cryo.driveFrequency"), q(props.drive_frequency_hz, "Hz")],
                [t("cryo.driveAxis"), (props.drive_axis ?? "z").toUpperCase()],
                [t("cryo.unit"), label("cryoUnit", props.unit ?? "both")],
              ]}
            />
          )}
          {props.kind === "drive" && (
            <Properties
              items={[
                [t("drive.stepAngle"), q(props.step_angle_deg, "deg")],
                [t("drive.pulseWidth"), q(props.pulse_width_ms, "ms")],
                [t("drive.gearRatio"), formatNumber(props.gear_ratio, locale)],
              ]}
            />
          )}
          {props.kind === "other" && <p>{props.description || "—"}</p>}
        </section>
      )}
    </div>
  );
}
