//! MuJoCo's MJCF schema: the elements allowed under each element, the attributes allowed on
//! each, and how many of an element one parent may hold; checked over the expanded tree before
//! anything is read, so a file means here what it means to MuJoCo.
//!
//! The table is MuJoCo 3.3.3's (`MJCF[]` in `src/xml/xml_native_reader.cc` of
//! google-deepmind/mujoco), written in the same layout: one entry per element, `name`, its
//! multiplicity (`!` exactly one, `?` at most one, `*` any number, `R` any number and it may
//! hold itself), the number of attributes MuJoCo declares, the attributes, and `;`; `<` and `>`
//! enclose an element's children. A `<default>` holds one entry per element it gives defaults
//! to, with the attributes a default may set. The checking follows `mjXSchema::Check` and
//! `NameMatch` (`src/xml/xml_util.cc`): the `body` entry also stands for `<worldbody>` (under
//! `<mujoco>`), `<frame>` and `<replicate>`; the content of a `<frame>` or `<replicate>` is not
//! checked (MuJoCo reads it with the body it belongs to; this loader refuses both elements).
//! `<include>` elements are already expanded (see [`super::super::xml`]).

use super::super::xml::{Node, Tree};
use super::super::HandError;
use std::sync::OnceLock;

/// The MuJoCo release whose schema this is.
pub const MUJOCO_VERSION: &str = "3.3.3";

/// Longest excerpt of an unknown name quoted in a message.
const MAX_QUOTE: usize = 32;

/// Largest edit distance at which a valid name is suggested for an unknown one.
const MAX_SUGGESTION_DISTANCE: usize = 2;

/// MuJoCo 3.3.3's `MJCF[]` table (see the module documentation for the layout).
const MJCF: &str = "
mujoco ! 1 model;
<
    compiler * 20 autolimits boundmass boundinertia settotalmass balanceinertia strippath
        coordinate angle fitaabb eulerseq meshdir texturedir discardvisual usethread
        fusestatic inertiafromgeom inertiagrouprange saveinertial assetdir alignfree;
    <
        lengthrange ? 10 mode useexisting uselimit accel maxforce timeconst timestep
            inttotal interval tolrange;
    >

    option * 27 timestep apirate impratio tolerance ls_tolerance noslip_tolerance
        ccd_tolerance gravity wind magnetic density viscosity o_margin o_solref o_solimp
        o_friction integrator cone jacobian solver iterations ls_iterations noslip_iterations
        ccd_iterations sdf_iterations sdf_initpoints actuatorgroupdisable;
    <
        flag ? 23 constraint equality frictionloss limit contact passive gravity clampctrl
            warmstart filterparent actuation refsafe sensor midphase eulerdamp autoreset
            override energy fwdinv invdiscrete multiccd island nativeccd;
    >

    size * 14 memory njmax nconmax nstack nuserdata nkey nuser_body nuser_jnt nuser_geom
        nuser_site nuser_cam nuser_tendon nuser_actuator nuser_sensor;

    visual * 0;
    <
        global ? 12 orthographic fovy ipd azimuth elevation linewidth glow offwidth offheight
            realtime ellipsoidinertia bvactive;
        quality ? 5 shadowsize offsamples numslices numstacks numquads;
        headlight ? 4 ambient diffuse specular active;
        map ? 13 stiffness stiffnessrot force torque alpha fogstart fogend znear zfar haze
            shadowclip shadowscale actuatortendon;
        scale ? 17 forcewidth contactwidth contactheight connect com camera light selectpoint
            jointlength jointwidth actuatorlength actuatorwidth framelength framewidth
            constraint slidercrank frustum;
        rgba ? 25 fog haze force inertia joint actuator actuatornegative actuatorpositive com
            camera light selectpoint connect contactpoint contactforce contactfriction
            contacttorque contactgap rangefinder constraint slidercrank crankbroken frustum bv
            bvactive;
    >

    statistic * 5 meaninertia meanmass meansize extent center;

    default R 1 class;
    <
        mesh ? 3 scale maxhullvert inertia;
        material ? 10 texture emission specular shininess reflectance metallic roughness rgba
            texrepeat texuniform;
        joint ? 22 type group pos axis springdamper limited actuatorfrclimited solreflimit
            solimplimit solreffriction solimpfriction stiffness range actuatorfrcrange
            actuatorgravcomp margin ref springref armature damping frictionloss user;
        geom ? 31 type pos quat contype conaffinity condim group priority size material
            friction mass density shellinertia solmix solref solimp margin gap fromto axisangle
            xyaxes zaxis euler hfield mesh fitscale rgba fluidshape fluidcoef user;
        site ? 13 type group pos quat material size fromto axisangle xyaxes zaxis euler rgba
            user;
        camera ? 17 orthographic fovy ipd resolution pos quat axisangle xyaxes zaxis euler mode
            focal focalpixel principal principalpixel sensorsize user;
        light ? 16 pos dir bulbradius intensity range directional type castshadow active
            attenuation cutoff exponent ambient diffuse specular mode;
        pair ? 7 condim friction solref solreffriction solimp gap margin;
        equality ? 3 active solref solimp;
        tendon ? 16 group limited range solreflimit solimplimit solreffriction solimpfriction
            frictionloss springlength width material margin stiffness damping rgba user;
        general ? 18 ctrllimited forcelimited actlimited ctrlrange forcerange actrange gear
            cranklength user group actdim dyntype gaintype biastype dynprm gainprm biasprm
            actearly;
        motor ? 8 ctrllimited forcelimited ctrlrange forcerange gear cranklength user group;
        position ? 13 ctrllimited forcelimited ctrlrange inheritrange forcerange gear
            cranklength user group kp kv dampratio timeconst;
        velocity ? 9 ctrllimited forcelimited ctrlrange forcerange gear cranklength user group
            kv;
        intvelocity ? 13 ctrllimited forcelimited ctrlrange forcerange actrange inheritrange
            gear cranklength user group kp kv dampratio;
        damper ? 8 forcelimited ctrlrange forcerange gear cranklength user group kv;
        cylinder ? 12 ctrllimited forcelimited ctrlrange forcerange gear cranklength user group
            timeconst area diameter bias;
        muscle ? 17 ctrllimited forcelimited ctrlrange forcerange gear cranklength user group
            timeconst range force scale lmin lmax vmax fpmax fvmax;
        adhesion ? 6 forcelimited ctrlrange forcerange gain user group;
    >

    extension * 0;
    <
        plugin * 1 plugin;
        <
            instance * 1 name;
            <
                config * 2 key value;
            >
        >
    >

    custom * 0;
    <
        numeric * 3 name size data;
        text * 2 name data;
        tuple * 1 name;
        <
            element * 3 objtype objname prm;
        >
    >

    asset * 0;
    <
        mesh * 14 name class content_type file vertex normal texcoord face refpos refquat scale
            smoothnormal maxhullvert inertia;
        <
            plugin * 2 plugin instance;
            <
                config * 2 key value;
            >
        >
        hfield * 7 name content_type file nrow ncol size elevation;
        skin * 9 name file material rgba inflate vertex texcoord face group;
        <
            bone * 5 body bindpos bindquat vertid vertweight;
        >
        texture * 24 name type colorspace content_type file gridsize gridlayout fileright
            fileleft fileup filedown filefront fileback builtin rgb1 rgb2 mark markrgb random
            width height hflip vflip nchannel;
        material * 12 name class texture texrepeat texuniform emission specular shininess
            reflectance metallic roughness rgba;
        <
            layer * 2 texture role;
        >
        model * 3 name file content_type;
    >

    body R 11 name childclass pos quat mocap axisangle xyaxes zaxis euler gravcomp user;
    <
        inertial ? 9 pos quat mass diaginertia axisangle xyaxes zaxis euler fullinertia;
        joint * 24 name class type group pos axis springdamper limited actuatorfrclimited
            solreflimit solimplimit solreffriction solimpfriction stiffness range
            actuatorfrcrange actuatorgravcomp margin ref springref armature damping frictionloss
            user;
        freejoint * 3 name group align;
        geom * 33 name class type contype conaffinity condim group priority size material
            friction mass density shellinertia solmix solref solimp margin gap fromto pos quat
            axisangle xyaxes zaxis euler hfield mesh fitscale rgba fluidshape fluidcoef user;
        <
            plugin * 2 plugin instance;
            <
                config * 2 key value;
            >
        >
        attach * 3 model body prefix;
        site * 15 name class type group pos quat material size fromto axisangle xyaxes zaxis
            euler rgba user;
        camera * 20 name class orthographic fovy ipd resolution pos quat axisangle xyaxes zaxis
            euler mode target focal focalpixel principal principalpixel sensorsize user;
        light * 20 name class directional type castshadow active pos dir bulbradius intensity
            range attenuation cutoff exponent ambient diffuse specular mode target texture;
        plugin * 2 plugin instance;
        <
            config * 2 key value;
        >
        composite * 9 prefix type count offset vertex initial curve size quat;
        <
            joint * 17 kind group stiffness damping armature solreffix solimpfix type axis
                limited range margin solreflimit solimplimit frictionloss solreffriction
                solimpfriction;
            skin ? 6 texcoord material group rgba inflate subgrid;
            geom ? 17 type contype conaffinity condim group priority size material rgba
                friction mass density solmix solref solimp margin gap;
            site ? 4 group size material rgba;
            plugin * 2 plugin instance;
            <
                config * 2 key value;
            >
        >
        flexcomp * 26 name type group dim dof count spacing radius rigid mass inertiabox scale
            file point element texcoord material rgba flatskin pos quat axisangle xyaxes zaxis
            euler origin;
        <
            edge ? 5 equality solref solimp stiffness damping;
            elasticity ? 5 young poisson damping thickness elastic2d;
            contact ? 14 contype conaffinity condim priority friction solmix solref solimp
                margin gap internal selfcollide activelayers vertcollide;
            pin * 4 id range grid gridrange;
            plugin * 2 plugin instance;
            <
                config * 2 key value;
            >
        >
    >

    deformable * 0;
    <
        flex * 13 name group dim radius material rgba flatskin body vertex element texcoord
            elemtexcoord node;
        <
            contact ? 14 contype conaffinity condim priority friction solmix solref solimp
                margin gap internal selfcollide activelayers vertcollide;
            edge ? 2 stiffness damping;
            elasticity ? 5 young poisson damping thickness elastic2d;
        >
        skin * 9 name file material rgba inflate vertex texcoord face group;
        <
            bone * 5 body bindpos bindquat vertid vertweight;
        >
    >

    contact * 0;
    <
        pair * 11 name class geom1 geom2 condim friction solref solreffriction solimp gap
            margin;
        exclude * 3 name body1 body2;
    >

    equality * 0;
    <
        connect * 10 name class body1 body2 anchor site1 site2 active solref solimp;
        weld * 12 name class body1 body2 relpose anchor site1 site2 active solref solimp
            torquescale;
        joint * 8 name class joint1 joint2 polycoef active solref solimp;
        tendon * 8 name class tendon1 tendon2 polycoef active solref solimp;
        flex * 6 name class flex active solref solimp;
    >

    tendon * 0;
    <
        spatial * 21 name class group limited actuatorfrclimited range actuatorfrcrange
            solreflimit solimplimit solreffriction solimpfriction frictionloss springlength
            width material margin stiffness damping armature rgba user;
        <
            site * 1 site;
            geom * 2 geom sidesite;
            pulley * 1 divisor;
        >
        fixed * 18 name class group limited actuatorfrclimited range actuatorfrcrange
            solreflimit solimplimit solreffriction solimpfriction frictionloss springlength
            margin stiffness damping armature user;
        <
            joint * 2 joint coef;
        >
    >

    actuator * 0;
    <
        general * 29 name class group ctrllimited forcelimited actlimited ctrlrange forcerange
            actrange lengthrange gear cranklength user joint jointinparent tendon slidersite
            cranksite site refsite body actdim dyntype gaintype biastype dynprm gainprm biasprm
            actearly;
        motor * 18 name class group ctrllimited forcelimited ctrlrange forcerange lengthrange
            gear cranklength user joint jointinparent tendon slidersite cranksite site refsite;
        position * 23 name class group ctrllimited forcelimited ctrlrange inheritrange
            forcerange lengthrange gear cranklength user joint jointinparent tendon slidersite
            cranksite site refsite kp kv dampratio timeconst;
        velocity * 19 name class group ctrllimited forcelimited ctrlrange forcerange
            lengthrange gear cranklength user joint jointinparent tendon slidersite cranksite
            site refsite kv;
        intvelocity * 23 name class group ctrllimited forcelimited ctrlrange forcerange
            actrange inheritrange lengthrange gear cranklength user joint jointinparent tendon
            slidersite cranksite site refsite kp kv dampratio;
        damper * 18 name class group forcelimited ctrlrange forcerange lengthrange gear
            cranklength user joint jointinparent tendon slidersite cranksite site refsite kv;
        cylinder * 22 name class group ctrllimited forcelimited ctrlrange forcerange
            lengthrange gear cranklength user joint jointinparent tendon slidersite cranksite
            site refsite timeconst area diameter bias;
        muscle * 26 name class group ctrllimited forcelimited ctrlrange forcerange lengthrange
            gear cranklength user joint jointinparent tendon slidersite cranksite timeconst
            tausmooth range force scale lmin lmax vmax fpmax fvmax;
        adhesion * 9 name class group forcelimited ctrlrange forcerange user body gain;
        plugin * 25 name class plugin instance group ctrllimited forcelimited actlimited
            ctrlrange forcerange actrange lengthrange gear cranklength joint jointinparent site
            actdim dyntype dynprm tendon cranksite slidersite user actearly;
        <
            config * 2 key value;
        >
    >

    sensor * 0;
    <
        touch * 5 name site cutoff noise user;
        accelerometer * 5 name site cutoff noise user;
        velocimeter * 5 name site cutoff noise user;
        gyro * 5 name site cutoff noise user;
        force * 5 name site cutoff noise user;
        torque * 5 name site cutoff noise user;
        magnetometer * 5 name site cutoff noise user;
        camprojection * 6 name site camera cutoff noise user;
        rangefinder * 5 name site cutoff noise user;
        jointpos * 5 name joint cutoff noise user;
        jointvel * 5 name joint cutoff noise user;
        tendonpos * 5 name tendon cutoff noise user;
        tendonvel * 5 name tendon cutoff noise user;
        actuatorpos * 5 name actuator cutoff noise user;
        actuatorvel * 5 name actuator cutoff noise user;
        actuatorfrc * 5 name actuator cutoff noise user;
        jointactuatorfrc * 5 name joint cutoff noise user;
        tendonactuatorfrc * 5 name tendon cutoff noise user;
        ballquat * 5 name joint cutoff noise user;
        ballangvel * 5 name joint cutoff noise user;
        jointlimitpos * 5 name joint cutoff noise user;
        jointlimitvel * 5 name joint cutoff noise user;
        jointlimitfrc * 5 name joint cutoff noise user;
        tendonlimitpos * 5 name tendon cutoff noise user;
        tendonlimitvel * 5 name tendon cutoff noise user;
        tendonlimitfrc * 5 name tendon cutoff noise user;
        framepos * 8 name objtype objname reftype refname cutoff noise user;
        framequat * 8 name objtype objname reftype refname cutoff noise user;
        framexaxis * 8 name objtype objname reftype refname cutoff noise user;
        frameyaxis * 8 name objtype objname reftype refname cutoff noise user;
        framezaxis * 8 name objtype objname reftype refname cutoff noise user;
        framelinvel * 8 name objtype objname reftype refname cutoff noise user;
        frameangvel * 8 name objtype objname reftype refname cutoff noise user;
        framelinacc * 6 name objtype objname cutoff noise user;
        frameangacc * 6 name objtype objname cutoff noise user;
        subtreecom * 5 name body cutoff noise user;
        subtreelinvel * 5 name body cutoff noise user;
        subtreeangmom * 5 name body cutoff noise user;
        distance * 8 name geom1 geom2 body1 body2 cutoff noise user;
        normal * 8 name geom1 geom2 body1 body2 cutoff noise user;
        fromto * 8 name geom1 geom2 body1 body2 cutoff noise user;
        e_potential * 4 name cutoff noise user;
        e_kinetic * 4 name cutoff noise user;
        clock * 4 name cutoff noise user;
        user * 9 name objtype objname datatype needstage dim cutoff noise user;
        plugin * 9 name plugin instance cutoff objtype objname reftype refname user;
        <
            config * 2 key value;
        >
    >

    keyframe * 0;
    <
        key * 8 name time qpos qvel act mpos mquat ctrl;
    >
>
";

/// How many of an element one parent may hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Count {
    /// `!`: exactly one (only the root, `<mujoco>`, is so).
    One,
    /// `?`: at most one.
    AtMostOne,
    /// `*`: any number.
    Any,
    /// `R`: any number, and it may hold itself.
    Recursive,
}

/// One entry of the table.
#[derive(Debug)]
struct Entry {
    name: &'static str,
    count: Count,
    attributes: Vec<&'static str>,
    /// Indices into [`Schema::entries`].
    children: Vec<usize>,
}

/// The parsed table: entry 0 is `<mujoco>`.
#[derive(Debug)]
struct Schema {
    entries: Vec<Entry>,
}

/// Reads the table text (the layout of the module documentation), checking each entry's
/// declared number of attributes.
fn parse(text: &'static str) -> Result<Schema, String> {
    let mut entries: Vec<Entry> = Vec::new();
    // The entries whose children are being read, innermost last.
    let mut open: Vec<usize> = Vec::new();
    let mut tokens = text.split_ascii_whitespace();
    while let Some(token) = tokens.next() {
        match token {
            "<" => open.push(entries.len().checked_sub(1).ok_or("`<` before any entry")?),
            ">" => {
                open.pop().ok_or("unbalanced `>`")?;
            }
            name => {
                let count = match tokens.next() {
                    Some("!") => Count::One,
                    Some("?") => Count::AtMostOne,
                    Some("*") => Count::Any,
                    Some("R") => Count::Recursive,
                    other => return Err(format!("{name}: bad multiplicity {other:?}")),
                };
                let declared = tokens.next().unwrap_or_default();
                let (declared, mut last) = declared
                    .strip_suffix(';')
                    .map_or((declared, false), |n| (n, true));
                let declared: usize = declared
                    .parse()
                    .map_err(|_| format!("{name}: no attribute count"))?;
                let mut attributes = Vec::new();
                while !last {
                    let a = tokens.next().ok_or_else(|| format!("{name}: no `;`"))?;
                    let a = match a.strip_suffix(';') {
                        Some(a) => {
                            last = true;
                            a
                        }
                        None => a,
                    };
                    if !a.is_empty() {
                        attributes.push(a);
                    }
                }
                if attributes.len() != declared {
                    return Err(format!(
                        "{name}: {} attributes, {declared} declared",
                        attributes.len()
                    ));
                }
                let id = entries.len();
                match open.last() {
                    Some(&parent) => entries[parent].children.push(id),
                    None if id == 0 => {}
                    None => return Err(format!("{name}: a second root entry")),
                }
                entries.push(Entry {
                    name,
                    count,
                    attributes,
                    children: Vec::new(),
                });
            }
        }
    }
    if !open.is_empty() || entries.is_empty() {
        return Err("unbalanced `<`, or no entries".to_string());
    }
    Ok(Schema { entries })
}

fn schema() -> &'static Schema {
    static SCHEMA: OnceLock<Schema> = OnceLock::new();
    SCHEMA.get_or_init(|| parse(MJCF).expect("the MJCF schema table is well formed"))
}

impl Schema {
    /// Whether entry `e` describes an element `tag` at depth `level` (the root is at 0), as
    /// MuJoCo's `NameMatch`: the `body` entry is `<worldbody>` at depth 1, and `<body>`
    /// elsewhere, and `<frame>` and `<replicate>` at any depth but the root's.
    fn matches(&self, e: usize, tag: &str, level: usize) -> bool {
        let name = self.entries[e].name;
        if name == "body"
            && ((level == 1 && tag == "worldbody")
                || (level != 1 && tag == "body")
                || (level >= 1 && (tag == "frame" || tag == "replicate")))
        {
            return true;
        }
        name == tag
    }

    /// The element names entry `e` (at depth `level`) may hold, in table order.
    fn child_names(&self, e: usize, level: usize) -> Vec<&'static str> {
        let entry = &self.entries[e];
        let mut names = Vec::new();
        let family = |names: &mut Vec<&'static str>, level: usize| {
            names.push(if level == 1 { "worldbody" } else { "body" });
            names.extend(["frame", "replicate"]);
        };
        for &c in &entry.children {
            match self.entries[c].name {
                "body" => family(&mut names, level + 1),
                name => names.push(name),
            }
        }
        if entry.count == Count::Recursive {
            match entry.name {
                "body" => family(&mut names, level + 1),
                name => names.push(name),
            }
        }
        names
    }
}

/// Checks every element of `tree` against MuJoCo's schema: the root is `<mujoco>`; each
/// element is one its parent may hold, with attributes it may have; an element MuJoCo allows
/// once under a parent is there once.
///
/// A wrong root, or an element repeated that MuJoCo allows once (which of them would count?),
/// is an error. An unknown attribute or element is a warning (returned, in document order),
/// naming the file, line and element, and the closest valid name when one is within an edit
/// distance of 2: MuJoCo 3.3.3 refuses it, and the loader reads past it (so that files for
/// newer MuJoCo versions, whose schemas have more, still load), but a misspelt `range` leaves
/// a joint without limits, which the warning says.
pub fn check(tree: &Tree) -> Result<Vec<String>, HandError> {
    let mut warnings = Vec::new();
    let schema = schema();
    let root = tree.root();
    if !schema.matches(0, &root.tag, 0) {
        return Err(root.error(format!(
            "unknown element: the root of an MJCF file is <{}>",
            schema.entries[0].name
        )));
    }
    // (element, its entry, its depth), depth first.
    let mut stack: Vec<(&Node, usize, usize)> = vec![(root, 0, 0)];
    while let Some((node, e, level)) = stack.pop() {
        let entry = &schema.entries[e];
        for (name, _) in &node.attributes {
            if !entry.attributes.contains(&name.as_str()) {
                warnings.push(
                    node.error(format!(
                        "unknown attribute `{}`{} (MuJoCo {MUJOCO_VERSION} refuses attributes its \
                     schema does not list for <{}>; it is read past)",
                        quote(name),
                        suggestion(name, &entry.attributes),
                        node.tag
                    ))
                    .to_string(),
                );
            }
        }
        let mut held = vec![0usize; entry.children.len()];
        let start = stack.len();
        for child in tree.children(node) {
            if entry.count == Count::Recursive && child.tag == entry.name {
                stack.push((child, e, level + 1));
            } else if let Some(k) = entry
                .children
                .iter()
                .position(|&c| schema.matches(c, &child.tag, level + 1))
            {
                held[k] += 1;
                stack.push((child, entry.children[k], level + 1));
            } else if !(entry.count == Count::Recursive && schema.matches(e, &child.tag, level + 1))
            {
                warnings.push(
                    child
                        .error(format!(
                            "unknown element{} (MuJoCo {MUJOCO_VERSION}'s schema has no <{}> inside <{}>; it is read past)",
                            suggestion(&child.tag, &schema.child_names(e, level)),
                            quote(&child.tag),
                            node.tag
                        ))
                        .to_string(),
                );
            }
        }
        stack[start..].reverse();
        for (&c, &n) in entry.children.iter().zip(&held) {
            let child = &schema.entries[c];
            if matches!(child.count, Count::One | Count::AtMostOne) && n > 1 {
                return Err(node.error(format!(
                    "has {n} <{}> elements: MuJoCo allows one at most",
                    child.name
                )));
            }
        }
    }
    Ok(warnings)
}

/// The start of `name`, to quote in a message.
fn quote(name: &str) -> String {
    name.chars().take(MAX_QUOTE).collect()
}

/// `": did you mean `x`?"` for the closest of `valid` to `name` within
/// [`MAX_SUGGESTION_DISTANCE`] (the first of equals, in table order), else nothing.
fn suggestion(name: &str, valid: &[&str]) -> String {
    valid
        .iter()
        .filter_map(|v| distance(name, v).map(|d| (d, *v)))
        .min_by_key(|&(d, _)| d)
        .map(|(_, v)| format!(": did you mean `{v}`?"))
        .unwrap_or_default()
}

/// The edit distance (insertions, deletions, substitutions and swaps of neighbours, each
/// one edit) between `a` and `b` if it is at most [`MAX_SUGGESTION_DISTANCE`]; the lengths are
/// compared first, so a long `a` costs no more than a short one.
fn distance(a: &str, b: &str) -> Option<usize> {
    let a: Vec<char> = a.chars().take(MAX_QUOTE + 1).collect();
    let b: Vec<char> = b.chars().collect();
    if a.len().abs_diff(b.len()) > MAX_SUGGESTION_DISTANCE {
        return None;
    }
    // d[i][j]: the distance between the first i of `a` and the first j of `b`.
    let mut d = vec![vec![0usize; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, cell) in d[0].iter_mut().enumerate() {
        *cell = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let mut best = (d[i - 1][j - 1] + usize::from(a[i - 1] != b[j - 1]))
                .min(d[i - 1][j] + 1)
                .min(d[i][j - 1] + 1);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                best = best.min(d[i - 2][j - 2] + 1);
            }
            d[i][j] = best;
        }
    }
    Some(d[a.len()][b.len()]).filter(|&d| d <= MAX_SUGGESTION_DISTANCE)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_parses_with_every_declared_attribute() {
        let schema = parse(MJCF).unwrap();
        assert_eq!(schema.entries[0].name, "mujoco");
        let top: Vec<&str> = schema.entries[0]
            .children
            .iter()
            .map(|&c| schema.entries[c].name)
            .collect();
        assert_eq!(
            top,
            [
                "compiler",
                "option",
                "size",
                "visual",
                "statistic",
                "default",
                "extension",
                "custom",
                "asset",
                "body",
                "deformable",
                "contact",
                "equality",
                "tendon",
                "actuator",
                "sensor",
                "keyframe"
            ]
        );
        assert!(parse("a * 2 b;").is_err());
        assert!(parse("a * 1 b; <").is_err());
    }

    #[test]
    fn suggestions_are_within_two_edits() {
        assert_eq!(distance("rnage", "range"), Some(1));
        assert_eq!(distance("rnage", "name"), Some(2));
        assert_eq!(distance("bodyy", "body"), Some(1));
        assert_eq!(distance("xyz", "range"), None);
        assert_eq!(
            suggestion("rnage", &["name", "range"]),
            ": did you mean `range`?"
        );
        assert_eq!(suggestion("colour", &["rgba"]), "");
    }
}
