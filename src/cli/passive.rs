//! The passive-constraint flags shared by `score`, `forces`, `fit` and `synth`.

use clap::Args;
use tendongrasp::hand::{HandModel, PassiveSpec};

/// Passive constraints beyond the hand file's own mechanics; they add to what the grasp file
/// declares (`metric.passive`).
#[derive(Debug, Args, Clone, Default)]
pub struct PassiveArgs {
    /// Joints treated as locked (they carry any torque), comma-separated: the paper's Shadow
    /// model is `--rigid rh_FFJ1,rh_MFJ1,rh_RFJ1,rh_LFJ1`.
    #[arg(long, value_delimiter = ',', value_name = "JOINTS")]
    pub rigid: Vec<String>,
    /// A stop "A <= B" that acts where the pose is on it (repeatable): the Shadow hand's
    /// `--inequality 'rh_FFJ1 <= rh_FFJ2'`.
    #[arg(long = "inequality", value_name = "A <= B")]
    pub inequalities: Vec<String>,
    /// Joints resting on a limit of their range get a one-sided reaction.
    #[arg(long)]
    pub joint_limits: bool,
}

impl PassiveArgs {
    /// The flags as a declaration in canonical form (`"A <= B"`), checked against the hand (an
    /// error names the flag).
    pub fn spec(&self, hand: &HandModel) -> anyhow::Result<PassiveSpec> {
        let spec = PassiveSpec {
            rigid: self.rigid.iter().map(|s| s.trim().to_string()).collect(),
            inequalities: self.inequalities.clone(),
            joint_limits: self.joint_limits,
        };
        match spec.resolve(hand) {
            Ok(resolved) => Ok(resolved.spec(hand)),
            Err(e) => {
                let flag = if e.field.starts_with("rigid") {
                    "--rigid"
                } else {
                    "--inequality"
                };
                anyhow::bail!("{flag}: {}", e.reason)
            }
        }
    }
}
