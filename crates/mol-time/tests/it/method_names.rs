//! A method prints as the name `Method::from_name` accepts, with its variant where the family
//! has several (NDF, the SDIRK tableau).

use mol_time::bdf::BdfOptions;
use mol_time::sdirk::{all_tableaus, sdirk4, SdirkOptions};
use mol_time::{Method, METHOD_NAMES};

#[test]
fn every_family_name_round_trips() {
    for name in METHOD_NAMES {
        let method = Method::from_name(name).unwrap();
        assert_eq!(method.name(), name);
        let again = Method::from_name(method.name()).unwrap();
        assert_eq!(again.name(), name);
    }
    for method in Method::registered() {
        assert!(METHOD_NAMES.contains(&method.name()), "{method}");
        assert!(method.to_string().starts_with(method.name()), "{method}");
    }
}

#[test]
fn every_family_and_every_tableau_is_registered_once() {
    let labels: Vec<String> = Method::registered().iter().map(|m| m.to_string()).collect();
    for name in METHOD_NAMES {
        assert!(
            labels.iter().any(|l| l.starts_with(name)),
            "{name}: {labels:?}"
        );
    }
    for tableau in all_tableaus() {
        let label = format!("sdirk ({})", tableau.name());
        assert_eq!(labels.iter().filter(|l| **l == label).count(), 1, "{label}");
    }
    assert_eq!(labels.len(), 2 + all_tableaus().len());
}

#[test]
fn display_names_the_variant() {
    assert_eq!(Method::from_name("bdf").unwrap().to_string(), "bdf");
    assert_eq!(Method::from_name("radau5").unwrap().to_string(), "radau5");
    assert_eq!(
        Method::from_name("sdirk").unwrap().to_string(),
        "sdirk (esdirk436l2sa)"
    );
    let ndf = Method::Bdf(BdfOptions {
        ndf: true,
        ..BdfOptions::default()
    });
    assert_eq!((ndf.name(), ndf.to_string().as_str()), ("bdf", "bdf (ndf)"));
    let sdirk = Method::Sdirk(SdirkOptions::with_tableau(sdirk4().unwrap()));
    assert_eq!(sdirk.to_string(), "sdirk (sdirk4)");
}
