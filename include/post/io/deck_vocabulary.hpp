#pragma once
/// \file
/// \brief The names a deck may assign, per namelist, with their type, size, unit and meaning;
/// and the check of a read deck against them.
///
/// The names and meanings are those the seed documents: its tables of the program control flags
/// (Table 11, NPC) and of the guidance flags (Table 12, IGUID), its descriptions of $SEARCH
/// ("Targeting and Optimization Input"), of the tables and their multipliers ("Tabular Data
/// Input"), and the comments on the cards of its decks (Figures 32-39). A name the seed does not
/// document is not here, and a deck that assigns it gets an error naming the nearest known names.
/// A table's multiplier is its table's name with the final T made M (PREST -> PRESM), so $TBLMLT
/// accepts the multiplier of every table listed here, and the mnemonic multipliers of the seed's
/// aerodynamic tables.

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "post/core/units.hpp"
#include "post/io/deck_structure.hpp"
#include "post/io/namelist.hpp"
#include "post/io/nearest_names.hpp"

namespace post {

/// \brief What a deck variable holds: an integer (a flag or a count; `3.` is read as 3), a real
/// number, a Hollerith name of a variable or table, or a Hollerith text (a title).
enum class DeckValueType { integer, real, name, text };

/// \brief The one-word name of `type`: integer, real, name or text.
constexpr std::string_view deck_value_type_word(DeckValueType type) {
  switch (type) {
    case DeckValueType::integer:
      return "integer";
    case DeckValueType::real:
      return "real";
    case DeckValueType::name:
      return "name";
    case DeckValueType::text:
      return "text";
  }
  return "";
}

/// \brief One deck variable: its POST name, the namelist it belongs to, its type, its number of
/// elements (1 for a scalar; 0 for an array whose length the seed does not state), the dimension
/// of a real (English units in a deck by default, seed "Event Criteria"), and what it is.
struct DeckVariable {
  std::string_view name;
  std::string_view namelist;
  DeckValueType type;
  int elements;
  Dimension dimension;
  std::string_view description;
};

/// \brief One table a deck may give in $TAB: its name (ending in T) and what it holds.
struct DeckTable {
  std::string_view name;
  std::string_view description;
};

/// \brief The variables of $SEARCH, $GENDAT and $TAB.
inline constexpr std::array kDeckVariables{
    // $SEARCH: the targeting and optimization formulation (seed, "Targeting and Optimization Input").
    DeckVariable{"SRCHM", "SEARCH", DeckValueType::integer, 1, Dimension::dimensionless,
                 "search mode; 4 = the accelerated projected gradient (Figure 34), 0 = fly the nominal only"},
    DeckVariable{"MAXITR", "SEARCH", DeckValueType::integer, 1, Dimension::dimensionless,
                 "the most iterations the search may take"},
    DeckVariable{"OPT", "SEARCH", DeckValueType::integer, 1, Dimension::dimensionless,
                 "type of optimization: 0 none, -1 minimize OPTVAR, +1 maximize it"},
    DeckVariable{"OPTVAR", "SEARCH", DeckValueType::name, 1, Dimension::dimensionless,
                 "the optimization variable: any output variable, by its Hollerith name"},
    DeckVariable{"OPTPH", "SEARCH", DeckValueType::real, 1, Dimension::dimensionless,
                 "the event at whose plus side OPTVAR is optimized"},
    DeckVariable{"WOPT", "SEARCH", DeckValueType::real, 1, Dimension::dimensionless,
                 "the optimization variable's weight, about 1 over its anticipated value"},
    DeckVariable{"PCTCC", "SEARCH", DeckValueType::real, 1, Dimension::dimensionless,
                 "the fractional change of the controls in each iteration's first trial step"},
    DeckVariable{"CONEPS", "SEARCH", DeckValueType::real, 0, Dimension::dimensionless,
                 "the search's convergence tolerances"},
    DeckVariable{"MODEW", "SEARCH", DeckValueType::integer, 1, Dimension::dimensionless,
                 "the scaling (weighting) mode of the controls"},
    DeckVariable{"NPAD", "SEARCH", DeckValueType::integer, 0, Dimension::dimensionless,
                 "constants of the automatic perturbation selection (Figure 34)"},
    DeckVariable{"PDLMAX", "SEARCH", DeckValueType::real, 1, Dimension::dimensionless,
                 "a constant of the automatic perturbation selection (Figure 34)"},
    DeckVariable{"NINDV", "SEARCH", DeckValueType::integer, 1, Dimension::dimensionless,
                 "the number of control (independent) variables, at most 25"},
    DeckVariable{"INDVR", "SEARCH", DeckValueType::name, 25, Dimension::dimensionless,
                 "each control's Hollerith name: a $GENDAT variable, a table multiplier or TABLk"},
    DeckVariable{"INDPH", "SEARCH", DeckValueType::real, 25, Dimension::dimensionless,
                 "the event at whose start each control is set to its U"},
    DeckVariable{"U", "SEARCH", DeckValueType::real, 25, Dimension::dimensionless,
                 "each control's initial value, in the unit of the variable it sets"},
    DeckVariable{"PERT", "SEARCH", DeckValueType::real, 25, Dimension::dimensionless,
                 "each control's finite-difference perturbation (stored value 1e-4)"},
    DeckVariable{"TABL", "SEARCH", DeckValueType::name, 25, Dimension::dimensionless,
                 "monovariant tables whose Y values are controls (INDVR = TABL1, TABL2, ...)"},
    DeckVariable{"TABLY", "SEARCH", DeckValueType::integer, 25, Dimension::dimensionless,
                 "the index of the Y value of each TABL table that is a control"},
    DeckVariable{"NDEPV", "SEARCH", DeckValueType::integer, 1, Dimension::dimensionless,
                 "the number of dependent variables (constraints), at most 25"},
    DeckVariable{"DEPVR", "SEARCH", DeckValueType::name, 25, Dimension::dimensionless,
                 "each dependent variable's Hollerith name"},
    DeckVariable{"DEPPH", "SEARCH", DeckValueType::real, 25, Dimension::dimensionless,
                 "the event at whose plus side each dependent variable is constrained"},
    DeckVariable{"DEPVAL", "SEARCH", DeckValueType::real, 25, Dimension::dimensionless,
                 "each dependent variable's desired value, in its own unit"},
    DeckVariable{"DEPTL", "SEARCH", DeckValueType::real, 25, Dimension::dimensionless,
                 "each dependent variable's tolerance, in its own unit"},
    DeckVariable{"IDEPVR", "SEARCH", DeckValueType::integer, 25, Dimension::dimensionless,
                 "each constraint's type: 0 equality, 1 upper bound, -1 lower bound"},
    DeckVariable{"WU", "SEARCH", DeckValueType::real, 25, Dimension::dimensionless,
                 "each control's weight when MODEW = 0 (Figure 34: \"IF MODEW = 0, USE INPUT WU AS "
                 "WEIGHTING\"): the search moves WU times the control"},
    DeckVariable{"OPTTOL", "SEARCH", DeckValueType::real, 1, Dimension::dimensionless,
                 "this library's, not POST's: converged when two iteration pairs change OPTVAR by less "
                 "than this, in its unit (with UTOL)"},
    DeckVariable{"UTOL", "SEARCH", DeckValueType::real, 1, Dimension::dimensionless,
                 "this library's, not POST's: converged when two iteration pairs change the weighted "
                 "controls by less than this (with OPTTOL)"},
    DeckVariable{"LISTIN", "SEARCH", DeckValueType::integer, 1, Dimension::dimensionless,
                 "list the input namelists and tables (Figure 34)"},
    DeckVariable{"IDEB", "SEARCH", DeckValueType::integer, 1, Dimension::dimensionless,
                 "print the trial-step summary (Figure 34)"},
    DeckVariable{"ENDJOB", "SEARCH", DeckValueType::integer, 1, Dimension::dimensionless,
                 "1 ends the deck after this problem"},

    // $GENDAT: events and phases (seed, "Input Procedures" and Figure 23).
    DeckVariable{"EVENT", "GENDAT", DeckValueType::real, 2, Dimension::dimensionless,
                 "the event's number; a second element makes it a roving event"},
    DeckVariable{"CRITR", "GENDAT", DeckValueType::name, 1, Dimension::dimensionless,
                 "the Hollerith name of the variable whose value starts the event"},
    DeckVariable{"VALUE", "GENDAT", DeckValueType::real, 1, Dimension::dimensionless,
                 "the value of CRITR at which the event occurs, in its unit"},
    DeckVariable{"ENDPHS", "GENDAT", DeckValueType::integer, 1, Dimension::dimensionless,
                 "1 in the last namelist of an event's input"},
    DeckVariable{"ENDPRB", "GENDAT", DeckValueType::integer, 1, Dimension::dimensionless,
                 "1 in the final event ends the problem"},
    DeckVariable{"ENDJOB", "GENDAT", DeckValueType::integer, 1, Dimension::dimensionless,
                 "1 ends the deck after this problem"},
    DeckVariable{"TITLE", "GENDAT", DeckValueType::text, 0, Dimension::dimensionless,
                 "the problem's or phase's title, a Hollerith text"},
    DeckVariable{"FESN", "GENDAT", DeckValueType::real, 1, Dimension::dimensionless, "the final event's number"},
    DeckVariable{"MAXTIM", "GENDAT", DeckValueType::real, 1, Dimension::time, "the longest the trajectory may run"},
    DeckVariable{"ALTMIN", "GENDAT", DeckValueType::real, 1, Dimension::length,
                 "the lowest altitude the trajectory may reach"},
    DeckVariable{"ALTMAX", "GENDAT", DeckValueType::real, 1, Dimension::length,
                 "the highest altitude the trajectory may reach"},
    DeckVariable{"NPC", "GENDAT", DeckValueType::integer, 32, Dimension::dimensionless,
                 "the program control flags (Table 11): 1 conic, 2 integration method, 3 velocity and 4 "
                 "position initialization, 5 atmosphere, 6 winds, 7 acceleration limit, 8 aerodynamic "
                 "coefficient type, 9 propulsion type, 10 static trim, 11 functional inequality "
                 "constraints, 12 crossrange and downrange, 13 propellant jettison, 14 hold-down, 15 "
                 "aeroheating rate, 16 gravity model, 17 weight jettison, 18 termination, 19 input print, "
                 "20 step prediction, 21 flow rate, 22 throttling input, 23 velocity margin, 24 general "
                 "integration variable, 25 velocity losses, 26 special aeroheating, 27 integrated flow "
                 "rates, 28 tracking, 29 vacuum impact point, 30 weight calculation, 31 sun angles and "
                 "shadow, 32 parachute drag"},
    DeckVariable{"MDL", "GENDAT", DeckValueType::integer, 1, Dimension::dimensionless,
                 "the phase's print-block choice (Figure 32)"},
    DeckVariable{"PINC", "GENDAT", DeckValueType::real, 1, Dimension::time, "the print interval"},
    DeckVariable{"PRNT", "GENDAT", DeckValueType::name, 0, Dimension::dimensionless,
                 "the Hollerith names of the variables of the print block"},
    DeckVariable{"MONX", "GENDAT", DeckValueType::name, 0, Dimension::dimensionless,
                 "monitor variables: the variables whose extreme values are kept"},
    DeckVariable{"MONY", "GENDAT", DeckValueType::name, 0, Dimension::dimensionless,
                 "the variables recorded at each monitor variable's extreme"},
    DeckVariable{"NSPEC", "GENDAT", DeckValueType::integer, 0, Dimension::dimensionless, "special-variable selections"},
    DeckVariable{"SPECI", "GENDAT", DeckValueType::real, 0, Dimension::dimensionless, "special-variable inputs"},

    // $GENDAT: integration and time channels.
    DeckVariable{"ASMAX", "GENDAT", DeckValueType::real, 1, Dimension::dimensionless,
                 "the sensed-acceleration limit with NPC(7) = 1, in g (9.80665 m/s^2): POST's name, "
                 "which the seed does not print"},
    DeckVariable{"DT", "GENDAT", DeckValueType::real, 1, Dimension::time,
                 "the integration step (NPC(2) picks the method)"},
    DeckVariable{"TIME", "GENDAT", DeckValueType::real, 1, Dimension::time, "the initial time"},
    DeckVariable{"TIMRF", "GENDAT", DeckValueType::real, 3, Dimension::time,
                 "the three reference-time channels TIMRF1-3, reset to the value given"},
    DeckVariable{"DTIMR", "GENDAT", DeckValueType::real, 3, Dimension::dimensionless,
                 "the rates of the reference-time channels (1 = as time)"},

    // $GENDAT: the planet (seed, "Planet Model").
    DeckVariable{"RE", "GENDAT", DeckValueType::real, 1, Dimension::length, "the planet's equatorial radius"},
    DeckVariable{"RP", "GENDAT", DeckValueType::real, 1, Dimension::length, "the planet's polar radius"},
    DeckVariable{"MU", "GENDAT", DeckValueType::real, 1, Dimension::gravitational_parameter,
                 "the planet's gravitational parameter"},
    DeckVariable{"OMEGA", "GENDAT", DeckValueType::real, 1, Dimension::dimensionless,
                 "the planet's rotation rate, rad/s (Figure 32 gives 7.292115E-5)"},
    DeckVariable{"J2", "GENDAT", DeckValueType::real, 1, Dimension::dimensionless, "the second zonal harmonic"},
    DeckVariable{"J3", "GENDAT", DeckValueType::real, 1, Dimension::dimensionless, "the third zonal harmonic"},
    DeckVariable{"J4", "GENDAT", DeckValueType::real, 1, Dimension::dimensionless, "the fourth zonal harmonic"},

    // $GENDAT: the initial state (seed, Table 8).
    DeckVariable{"ALTITO", "GENDAT", DeckValueType::real, 1, Dimension::length,
                 "the initial altitude above the oblate planet"},
    DeckVariable{"GCLAT", "GENDAT", DeckValueType::real, 1, Dimension::angle, "the initial geocentric latitude"},
    DeckVariable{"GDLAT", "GENDAT", DeckValueType::real, 1, Dimension::angle, "the initial geodetic latitude"},
    DeckVariable{"LONG", "GENDAT", DeckValueType::real, 1, Dimension::angle, "the initial longitude"},
    DeckVariable{"VELI", "GENDAT", DeckValueType::real, 1, Dimension::speed, "the initial inertial speed"},
    DeckVariable{"GAMMAI", "GENDAT", DeckValueType::real, 1, Dimension::angle,
                 "the initial inertial flight-path angle"},
    DeckVariable{"AZVELI", "GENDAT", DeckValueType::real, 1, Dimension::angle, "the initial inertial velocity azimuth"},
    DeckVariable{"VELR", "GENDAT", DeckValueType::real, 1, Dimension::speed, "the initial Earth-relative speed"},
    DeckVariable{"GAMMAR", "GENDAT", DeckValueType::real, 1, Dimension::angle,
                 "the initial relative flight-path angle"},
    DeckVariable{"AZVELR", "GENDAT", DeckValueType::real, 1, Dimension::angle, "the initial relative velocity azimuth"},

    // $GENDAT: the vehicle.
    DeckVariable{"WGTSG", "GENDAT", DeckValueType::real, 1, Dimension::weight, "the gross weight at the phase's start"},
    DeckVariable{"WPROPI", "GENDAT", DeckValueType::real, 1, Dimension::weight, "the initial propellant weight"},
    DeckVariable{"WJETT", "GENDAT", DeckValueType::real, 1, Dimension::weight, "a weight jettisoned at the event"},
    DeckVariable{"NENG", "GENDAT", DeckValueType::integer, 1, Dimension::dimensionless, "the number of rocket engines"},
    DeckVariable{"SREF", "GENDAT", DeckValueType::real, 1, Dimension::area, "the aerodynamic reference area"},
    DeckVariable{"LREF", "GENDAT", DeckValueType::real, 1, Dimension::length, "the aerodynamic reference length"},
    DeckVariable{"RN", "GENDAT", DeckValueType::real, 1, Dimension::length, "the nose radius of the aeroheating model"},
    DeckVariable{"ITAP", "GENDAT", DeckValueType::integer, 0, Dimension::dimensionless,
                 "the thermal-protection panels' material selections"},
    DeckVariable{"ARP", "GENDAT", DeckValueType::real, 0, Dimension::area, "the thermal-protection panels' areas"},
    DeckVariable{"HRAT", "GENDAT", DeckValueType::real, 0, Dimension::dimensionless,
                 "each panel's heat rate as a ratio of the reference heat rate"},

    // $GENDAT: steering (seed, "Guidance and Control", Table 12).
    DeckVariable{"IGUID", "GENDAT", DeckValueType::integer, 15, Dimension::dimensionless,
                 "the guidance and steering flags (Table 12): 1 type of steering, 2 channel selector, 3 "
                 "all-channel aerodynamic option, 4 Euler angle steering, 5 rate combinations, 6-11 "
                 "separate channels for angle of attack, sideslip, bank, yaw, pitch and roll, 12 body "
                 "rate initialization, 13 yaw reference, 14 open or closed loop, 15 open-loop override"},
    DeckVariable{"ALPHA", "GENDAT", DeckValueType::real, 1, Dimension::angle, "the angle of attack"},
    DeckVariable{"DALPHA", "GENDAT", DeckValueType::real, 1, Dimension::angle,
                 "the angle of attack the piecewise-linear steering goes to"},
    DeckVariable{"BNKANG", "GENDAT", DeckValueType::real, 1, Dimension::angle, "the bank angle"},
    DeckVariable{"DBANK", "GENDAT", DeckValueType::real, 1, Dimension::angle,
                 "the bank angle the piecewise-linear steering goes to"},
    DeckVariable{"BNKPC", "GENDAT", DeckValueType::real, 4, Dimension::angle,
                 "the bank-angle polynomial's coefficients"},
    DeckVariable{"PITPC", "GENDAT", DeckValueType::real, 4, Dimension::angle,
                 "the pitch polynomial's coefficients (PITPC(2) the pitch rate, deg/s)"},
    DeckVariable{"YAWPC", "GENDAT", DeckValueType::real, 4, Dimension::angle, "the yaw polynomial's coefficients"},
    DeckVariable{"ROLPC", "GENDAT", DeckValueType::real, 4, Dimension::angle, "the roll polynomial's coefficients"},
    DeckVariable{"KDG", "GENDAT", DeckValueType::real, 3, Dimension::dimensionless,
                 "the linear-feedback steering's gains on each channel's feedback variable"},
    DeckVariable{"KRG", "GENDAT", DeckValueType::real, 3, Dimension::dimensionless,
                 "the linear-feedback steering's gains on the feedback variable's rate"},
    DeckVariable{"IDGF", "GENDAT", DeckValueType::integer, 3, Dimension::dimensionless,
                 "the linear-feedback steering's choice of desired value per channel"},
    DeckVariable{"DGF", "GENDAT", DeckValueType::name, 3, Dimension::dimensionless,
                 "the Hollerith name of each channel's feedback variable"},

    // $GENDAT: the 6D additions of Figure 39.
    DeckVariable{"DTG", "GENDAT", DeckValueType::real, 1, Dimension::time,
                 "a second step of 6D POST, equal to DT in Figure 39 (the seed does not define it)"},
    DeckVariable{"AZL", "GENDAT", DeckValueType::real, 1, Dimension::angle,
                 "an azimuth Figure 39 sets equal to AZVELR (the seed does not define it)"},
    DeckVariable{"DREFR", "GENDAT", DeckValueType::real, 1, Dimension::length,
                 "the reference length of the rolling moment (6D)"},
    DeckVariable{"DREFP", "GENDAT", DeckValueType::real, 1, Dimension::length,
                 "the reference length of the pitching moment (6D)"},
    DeckVariable{"DREFY", "GENDAT", DeckValueType::real, 1, Dimension::length,
                 "the reference length of the yawing moment (6D)"},
    DeckVariable{"LATREF", "GENDAT", DeckValueType::real, 1, Dimension::angle,
                 "the latitude of the range calculation's reference (NPC(12) = 1)"},
    DeckVariable{"LONREF", "GENDAT", DeckValueType::real, 1, Dimension::angle,
                 "the longitude of the range calculation's reference (NPC(12) = 1)"},
    DeckVariable{"AZREF", "GENDAT", DeckValueType::real, 1, Dimension::angle,
                 "the azimuth of the range calculation's reference (NPC(12) = 1)"},
    DeckVariable{"NAUTOP", "GENDAT", DeckValueType::integer, 1, Dimension::dimensionless,
                 "the autopilot option (6D, Figure 39)"},
    DeckVariable{"YAWR", "GENDAT", DeckValueType::real, 1, Dimension::angle,
                 "the initial relative Euler yaw, from which 6D POST initializes the quaternion"},
    DeckVariable{"PITR", "GENDAT", DeckValueType::real, 1, Dimension::angle, "the initial relative Euler pitch"},
    DeckVariable{"ROLR", "GENDAT", DeckValueType::real, 1, Dimension::angle, "the initial relative Euler roll"},
    DeckVariable{"ROLBD", "GENDAT", DeckValueType::real, 1, Dimension::angular_rate,
                 "a roll rate given with the initial Euler angles in Figure 39 (the seed does not define it)"},
    DeckVariable{"PITBD", "GENDAT", DeckValueType::real, 1, Dimension::angular_rate,
                 "a pitch rate given with the initial Euler angles in Figure 39 (the seed does not define it)"},
    DeckVariable{"YAWBD", "GENDAT", DeckValueType::real, 1, Dimension::angular_rate,
                 "a yaw rate given with the initial Euler angles in Figure 39 (the seed does not define it)"},

    // $TAB.
    DeckVariable{"TABLE", "TAB", DeckValueType::real, 0, Dimension::dimensionless,
                 "the table: its name, number of arguments, argument names, sizes, options and values"},
    DeckVariable{"ENDPHS", "TAB", DeckValueType::integer, 1, Dimension::dimensionless,
                 "1 in the last $TAB of an event's input"},
    DeckVariable{"ENDPHS", "TBLMLT", DeckValueType::integer, 1, Dimension::dimensionless,
                 "1 if $TBLMLT is the last namelist of an event's input"},
};

/// \brief The tables a deck may give, each with a numeric multiplier (T made M) in $TBLMLT.
inline constexpr std::array kDeckTables{
    DeckTable{"CAT", "axial-force coefficient"},
    DeckTable{"CNT", "normal-force coefficient"},
    DeckTable{"CNAT", "normal-force coefficient slope"},
    DeckTable{"CDT", "drag coefficient"},
    DeckTable{"CLT", "lift coefficient"},
    DeckTable{"CYBT", "side-force coefficient"},
    DeckTable{"CWBT", "yawing-moment coefficient (seed, mnemonic multipliers)"},
    DeckTable{"CADPT", "axial-force coefficient increment of the pitch deflection"},
    DeckTable{"CDDPT", "drag coefficient increment of the pitch deflection"},
    DeckTable{"CDDYT", "drag coefficient increment of the yaw deflection"},
    DeckTable{"CLDPT", "lift coefficient increment of the pitch deflection"},
    DeckTable{"CMDPT", "pitching-moment coefficient increment of the pitch deflection"},
    DeckTable{"CNDPT", "normal-force coefficient increment of the pitch deflection"},
    DeckTable{"CWDYT", "yawing-moment coefficient increment of the yaw deflection"},
    DeckTable{"CYDYT", "side-force coefficient increment of the yaw deflection"},
    DeckTable{"ALPHAT", "angle of attack"},
    DeckTable{"PITT", "pitch angle"},
    DeckTable{"PREST", "pressure"},
    DeckTable{"TVC1T", "thrust of engine 1"},
    DeckTable{"WD1T", "weight flow rate of engine 1"},
    DeckTable{"AE1T", "exit area of engine 1"},
    DeckTable{"GNOM3T", "nominal value of the linear-feedback steering's channel 3"},
    DeckTable{"GNMX3T", "upper limit of the linear-feedback steering's channel 3"},
    DeckTable{"GNMN3T", "lower limit of the linear-feedback steering's channel 3"},
    DeckTable{"GDF3T", "desired value of the linear-feedback steering's channel 3 feedback variable"},
    DeckTable{"WUA1T", "unit weight of the thermal protection (Figure 32)"},
};

/// \brief The seed's mnemonic multipliers of aerodynamic tables (seed, "Tabular Data Input").
inline constexpr std::array<std::string_view, 16> kMnemonicMultipliers{
    "CADPNM", "CADYNM", "CANM",  "CDDPNM", "CDDYNM", "CDNM",   "CLDPNM", "CLNM",
    "CMANM",  "CMDPNM", "CNANM", "CNDPNM", "CWBNM",  "CWDYNM", "CYBNM",  "CYDYNM"};

/// \brief The entry for `name` in `namelist`, or null.
inline const DeckVariable* find_deck_variable(std::string_view namelist, std::string_view name) {
  for (const DeckVariable& variable : kDeckVariables)
    if (variable.namelist == namelist && variable.name == name) return &variable;
  return nullptr;
}

/// \brief The table named `name` (a $TAB's TABLE(1), or a multiplier's table), or null.
inline const DeckTable* find_deck_table(std::string_view name) {
  for (const DeckTable& table : kDeckTables)
    if (table.name == name) return &table;
  return nullptr;
}

namespace detail {

/// \brief The names `namelist` accepts, for suggestions.
inline std::vector<std::string> names_of(std::string_view namelist) {
  std::vector<std::string> names;
  for (const DeckVariable& variable : kDeckVariables)
    if (variable.namelist == namelist) names.emplace_back(variable.name);
  if (namelist == "TBLMLT") {
    for (const DeckTable& table : kDeckTables)
      names.push_back(std::string(table.name.substr(0, table.name.size() - 1)) + 'M');
    names.insert(names.end(), kMnemonicMultipliers.begin(), kMnemonicMultipliers.end());
  }
  return names;
}

/// \brief The entry of the $TBLMLT multiplier `name`: a known table's name with its T made M (a
/// number), or a mnemonic multiplier (a name); an empty entry for any other name.
inline DeckVariable multiplier_variable(std::string_view name) {
  for (const std::string_view mnemonic : kMnemonicMultipliers)
    if (mnemonic == name)
      return {mnemonic, "TBLMLT", DeckValueType::name, 1, Dimension::dimensionless, "a mnemonic table multiplier"};
  if (name.size() >= 2 && name.back() == 'M') {
    const std::string table = std::string(name.substr(0, name.size() - 1)) + 'T';
    if (const DeckTable* known = find_deck_table(table))
      return {name, "TBLMLT", DeckValueType::real, 1, Dimension::dimensionless, known->description};
  }
  return {};
}

inline const char* type_name(DeckValueType type) {
  switch (type) {
    case DeckValueType::integer:
      return "an integer";
    case DeckValueType::real:
      return "a number";
    case DeckValueType::name:
      return "a Hollerith name (nHNAME)";
    case DeckValueType::text:
      return "a Hollerith text";
  }
  return "a value";
}

inline bool value_fits(const NamelistValue& value, DeckValueType type) {
  switch (value.kind) {
    case NamelistValue::Kind::empty:
      return true;
    case NamelistValue::Kind::number:
      return type == DeckValueType::real ||
             (type == DeckValueType::integer && value.number == std::floor(value.number));
    case NamelistValue::Kind::text:
      return type == DeckValueType::name || type == DeckValueType::text;
    case NamelistValue::Kind::logical:
      return false;
  }
  return false;
}

}  // namespace detail

/// \brief Checks every assignment of `deck` against the vocabulary: the name known in its
/// namelist, the subscripts within the variable's elements, each value of the variable's type.
/// A $TAB's TABLE must name a known table; its other elements are numbers and argument names.
/// \throws DeckError at the first assignment or value in error, with the nearest known names.
inline void check_deck_names(const NamelistDeck& deck) {
  const DeckText& text = deck.text;
  for (const NamelistGroup& group : deck.groups) {
    for (const NamelistAssignment& assignment : group.assignments) {
      DeckVariable variable{};
      if (const DeckVariable* known = find_deck_variable(group.name, assignment.name))
        variable = *known;
      else if (group.name == "TBLMLT")
        variable = detail::multiplier_variable(assignment.name);
      if (variable.name.empty()) {
        const std::string near = did_you_mean(assignment.name, detail::names_of(group.name));
        text.fail(assignment.at,
                  assignment.name + " is not a $" + group.name + " variable" + (near.empty() ? "" : "; " + near),
                  "see `post variables --deck` for the names each namelist takes");
      }
      const std::size_t last = static_cast<std::size_t>(assignment.first_index) + assignment.values.size() - 1;
      if (variable.elements > 0 && last > static_cast<std::size_t>(variable.elements))
        text.fail(assignment.at,
                  assignment.name + " has " + std::to_string(variable.elements) +
                      (variable.elements == 1 ? " element" : " elements") + ", and this assignment reaches element " +
                      std::to_string(last),
                  variable.elements == 1 ? "give " + assignment.name + " one value"
                                         : "check the subscript and the number of values");
      if (group.name == "TAB" && assignment.name == "TABLE") {
        const NamelistValue& first = assignment.values.front();
        if (first.kind != NamelistValue::Kind::text || find_deck_table(first.trimmed_text()) == nullptr) {
          std::vector<std::string> tables;
          for (const DeckTable& table : kDeckTables)
            tables.emplace_back(table.name);
          const std::string name(first.kind == NamelistValue::Kind::text ? first.trimmed_text() : "");
          const std::string near = did_you_mean(name, tables);
          text.fail(first.at, "TABLE starts with the name of a known table" + (near.empty() ? "" : "; " + near),
                    "write the table's name as a Hollerith string, e.g. TABLE = 6HCDT   ,...");
        }
        continue;
      }
      for (const NamelistValue& value : assignment.values)
        if (!detail::value_fits(value, variable.type))
          text.fail(value.at, assignment.name + " takes " + detail::type_name(variable.type),
                    std::string("give ") + assignment.name + " " + detail::type_name(variable.type) + ": " +
                        std::string(variable.description));
    }
  }
}

}  // namespace post
